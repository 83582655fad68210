// The base fixture of the service tests: a real store in a temporary directory of its own, holding
// LinearExperiment(). One per test, used from the test's thread (the store itself is thread-safe).
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "test_experiment.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/temp_dir.h"

namespace ts::service::testing {

class LinearStoreTest : public ::testing::Test {
 protected:
  // A fixture deriving from this one checks HasFatalFailure() before using store_.
  void SetUp() override {
    auto store = store::ExperimentStore::Open(dir_.path() / "experiments.db");
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    store_ = std::move(store).value();
    ASSERT_TRUE(store_->Import(LinearExperiment()).ok());
  }

  // Declared before store_, so the store closes before its directory goes.
  ::ts::testing::TempDir dir_{"service"};
  std::unique_ptr<store::ExperimentStore> store_;
};

}  // namespace ts::service::testing
