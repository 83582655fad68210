#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "store_test_support.h"

namespace ts::store {
namespace {

using testing::MakeExperiment;

class ConcurrencyTest : public testing::StoreTest {
 protected:
  static constexpr int kPerThread = 12;
  static constexpr std::size_t kSensors = 9;

  // Imports kPerThread experiments named <prefix>-<i> into `store`; returns how many failed.
  static int ImportMany(ExperimentStore& store, const std::string& prefix) {
    int failures = 0;
    for (int i = 0; i < kPerThread; ++i)
      if (!store.Import(MakeExperiment(prefix + "-" + std::to_string(i), kSensors, 30)).ok()) ++failures;
    return failures;
  }
};

TEST_F(ConcurrencyTest, ImportsAndListsFromSeveralThreadsSeeWholeExperiments) {
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  std::atomic<int> import_failures{0};
  std::atomic<int> writers_left{2};
  std::atomic<int> bad_reads{0};
  std::atomic<int> reads{0};
  std::atomic<bool> reader_started{false};
  auto writer = [&](const std::string& prefix) {
    // Not before the reader runs: on a loaded machine the imports could otherwise all be done
    // before its first read, and nothing would have been read concurrently.
    while (!reader_started) std::this_thread::yield();
    import_failures += ImportMany(*store, prefix);
    --writers_left;
  };
  std::thread a(writer, "a");
  std::thread b(writer, "b");
  std::thread reader([&] {
    // Every listed experiment must be whole: all its sensors, and loadable in full.
    reader_started = true;
    do {
      auto list = store->List();
      if (!list.ok()) { ++bad_reads; continue; }
      for (std::size_t i = 0; i < list->size(); ++i) {
        if ((*list)[i].sensor_count != static_cast<int>(kSensors)) ++bad_reads;
        if (i > 0 && !((*list)[i - 1].name < (*list)[i].name)) ++bad_reads;
      }
      if (!list->empty()) {
        auto loaded = store->Load(list->back().name);
        if (!loaded.ok() || loaded->sensors.size() != kSensors) ++bad_reads;
      }
      ++reads;
    } while (writers_left > 0);
  });
  a.join();
  b.join();
  reader.join();
  EXPECT_EQ(import_failures, 0);
  EXPECT_EQ(bad_reads, 0);
  EXPECT_GT(reads, 0);
  auto list = store->List();
  ASSERT_TRUE(list.ok());
  EXPECT_EQ(list->size(), 2u * kPerThread);
}

TEST_F(ConcurrencyTest, TwoStoresOnOneFileImportTogether) {
  // Two connections: the second writer waits in busy_timeout for the first one's write lock.
  auto first = OpenStore();
  auto second = OpenStore();
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  int failures_a = 0, failures_b = 0;
  std::thread a([&] { failures_a = ImportMany(*first, "p"); });
  std::thread b([&] { failures_b = ImportMany(*second, "q"); });
  a.join();
  b.join();
  EXPECT_EQ(failures_a, 0);
  EXPECT_EQ(failures_b, 0);
  auto list = first->List();
  ASSERT_TRUE(list.ok());
  EXPECT_EQ(list->size(), 2u * kPerThread);
  auto loaded = second->Load("p-7");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  testing::ExpectSameExperiment(MakeExperiment("p-7", kSensors, 30), *loaded);
}

}  // namespace
}  // namespace ts::store
