// A comparison of two experiments for tests that round-trip one through a file format or the store:
// every metadata field equal, and every sample equal bit for bit (NaN equals NaN, 0.0 differs from
// -0.0). Differences fail the current test through GoogleTest, naming the field and the sensor.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "ts/core/experiment.h"

namespace ts::testing {

// Success when `a` and `b` have the same length and the same bits; else names the first difference.
::testing::AssertionResult SameBits(const std::vector<double>& a, const std::vector<double>& b);
::testing::AssertionResult SameBits(const std::vector<float>& a, const std::vector<float>& b);

// Fails the current test (with the field named) when `actual` differs from `expected` in any field
// or any bit of any sample.
void ExpectSameExperiment(const core::Experiment& expected, const core::Experiment& actual);

}  // namespace ts::testing
