// The sample experiment (samples/memorial-615b) read once per test binary with the real importer,
// and its field model, for the stream tests that compute real frames.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "ts/import/bundle.h"
#include "ts/service/field_model_cache.h"

namespace ts::stream::testing {

inline const std::shared_ptr<const core::Experiment>& SampleExperiment() {
  static const auto experiment = [] {
    auto read = import::ReadBundle(std::filesystem::path(TS_SAMPLES_DIR) / "memorial-615b");
    EXPECT_TRUE(read.ok()) << read.status().ToString();
    return std::make_shared<const core::Experiment>(read.ok() ? std::move(read).value() : core::Experiment{});
  }();
  return experiment;
}

}  // namespace ts::stream::testing
