// Frame encoding: one Memorial frame (t = 1200 s, 100k-point grid, the six fields) as float32 and
// quantized to 16 and 8 bits (ts/core/quantize.h): bytes per frame, the worst error per field
// against the encoder's stated bound, and the encode and decode times. Single-threaded.
#pragma once

#include "table.h"
#include "timing.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::bench {

// field, encoding, values, bytes, min, max, worst_error, stated_bound, encode_ms, decode_ms
Status RunEncoding(const core::Experiment& memorial, const TimingBudget& budget, Table& table);

}  // namespace ts::bench
