#include "encoding_bench.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "scenarios.h"
#include "ts/core/field_model.h"
#include "ts/core/quantize.h"

namespace ts::bench {
namespace {

// offset and scale as float32: what a quantized frame carries besides its codes.
constexpr std::size_t kHeaderBytes = 8;

}  // namespace

Status RunEncoding(const core::Experiment& memorial, const TimingBudget& budget, Table& table) {
  auto model = core::FieldModel::Create(memorial);
  if (!model.ok()) return model.status();
  const core::GridSpec grid = TunnelGrid(memorial.info.tunnel, GridSizes()[1]);
  auto frame = model->OnGrid(kVisibilityTime, kSixFields, grid);
  if (!frame.ok()) return frame.status();
  for (std::size_t f = 0; f < kSixFields.size(); ++f) {
    const std::vector<float>& values = frame->fields[f].values;
    const std::string name(core::FieldName(kSixFields[f]));
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const std::size_t n = values.size();
    table.Row({name, "float32", std::to_string(n), std::to_string(4 * n), Num(*lo), Num(*hi), "0", "0", "0", "0"});
    for (core::QuantizeBits bits : {core::QuantizeBits::k16, core::QuantizeBits::k8}) {
      Result<core::QuantizedFrame> q = Status::Internal("unset");
      const Timing enc = TimeIt([&] { q = core::Quantize(values, bits); }, budget);
      if (!q.ok()) return q.status();
      std::vector<float> decoded(n);
      Status failed;
      const Timing dec = TimeIt([&] { failed = core::Dequantize(*q, decoded); }, budget);
      TS_RETURN_IF_ERROR(failed);
      double worst = 0;
      for (std::size_t i = 0; i < n; ++i)
        worst = std::max(worst, std::abs(static_cast<double>(decoded[i]) - static_cast<double>(values[i])));
      table.Row({name, bits == core::QuantizeBits::k16 ? "uint16" : "uint8", std::to_string(n),
                 std::to_string(q->payload_bytes() + kHeaderBytes), Num(*lo), Num(*hi), Num(worst),
                 Num(q->max_abs_error), Num(enc.median_s * 1e3), Num(dec.median_s * 1e3)});
    }
  }
  return Status::Ok();
}

}  // namespace ts::bench
