#include "experiment_checks.h"

#include <google/protobuf/stubs/common.h>

#include <cmath>
#include <memory>
#include <string>

#include "fuzz_support.h"
#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"

namespace ts::fuzz {
namespace {

void CheckSeries(const core::Series& s, const std::string& what) {
  Require(s.times_s.size() == s.values.size(), what + ": times and values differ in count");
  for (std::size_t i = 0; i < s.times_s.size(); ++i) {
    Require(std::isfinite(s.times_s[i]), what + ": a time is not finite");
    Require(i == 0 || s.times_s[i] > s.times_s[i - 1], what + ": times do not increase");
  }
}

// Equal as the bundle format promises: same sensors and signals, same times, float32 values equal
// bit for bit or both missing (NaN).
bool SameSeries(const core::Series& a, const core::Series& b) {
  if (a.times_s != b.times_s || a.values.size() != b.values.size()) return false;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (std::isnan(a.values[i]) != std::isnan(b.values[i])) return false;
    if (!std::isnan(a.values[i]) && a.values[i] != b.values[i]) return false;
  }
  return true;
}

void CheckSame(const core::Experiment& a, const core::Experiment& b, const std::string& what) {
  Require(a.info.name == b.info.name, what + ": the name differs");
  Require(a.sensors.size() == b.sensors.size() && a.signals.size() == b.signals.size(),
          what + ": the sensor or signal count differs");
  for (std::size_t i = 0; i < a.sensors.size(); ++i) {
    Require(a.sensors[i].id == b.sensors[i].id, what + ": sensor ids differ");
    Require(SameSeries(a.sensors[i].series, b.sensors[i].series), what + ": sensor " + a.sensors[i].id + " differs");
  }
  for (std::size_t i = 0; i < a.signals.size(); ++i) {
    Require(a.signals[i].name == b.signals[i].name && SameSeries(a.signals[i].series, b.signals[i].series),
            what + ": signal " + a.signals[i].name + " differs");
  }
}

// What the wire accepts in a protobuf string (the same check protobuf's parser makes).
void CheckText(std::string_view text, const std::string& what) {
  Require(google::protobuf::internal::IsStructurallyValidUTF8(text.data(), static_cast<int>(text.size())),
          what + " is not valid UTF-8, so no client could parse a reply carrying it");
}

void CheckTexts(const core::Experiment& e, const std::string& w) {
  CheckText(e.info.name, w + ": the name");
  CheckText(e.info.title, w + ": the title");
  CheckText(e.info.description, w + ": the description");
  CheckText(e.info.source, w + ": the source");
  for (const auto& [key, range] : e.info.ranges) CheckText(key, w + ": a range name");
  for (const auto& [key, value] : e.info.derivation) CheckText(key, w + ": a derivation key");
  for (const core::Sensor& s : e.sensors) CheckText(s.id, w + ": a sensor id");
  for (const core::Signal& s : e.signals) CheckText(s.name, w + ": a signal name");
}

store::ExperimentStore& MemoryStore() {
  static std::unique_ptr<store::ExperimentStore> store = [] {
    auto opened = store::ExperimentStore::Open(":memory:");
    Require(opened.ok(), "an in-memory store does not open: " + opened.status().ToString());
    return std::move(opened).value();
  }();
  return *store;
}

}  // namespace

void CheckNotes(const std::vector<std::string>& notes, std::string_view who) {
  for (const std::string& note : notes) CheckText(note, std::string(who) + ": a note");
}

void CheckAcceptedExperiment(const core::Experiment& experiment, std::string_view who) {
  const std::string w(who);
  for (const core::Sensor& s : experiment.sensors) CheckSeries(s.series, w + ": sensor " + s.id);
  for (const core::Signal& s : experiment.signals) CheckSeries(s.series, w + ": signal " + s.name);
  CheckTexts(experiment, w);

  const auto dir = ScratchDir() / "written";
  const Status written = import::WriteBundle(experiment, dir);
  Require(written.ok(), w + ": an accepted experiment cannot be written as a bundle: " + written.ToString());
  auto back = import::ReadBundle(dir);
  Require(back.ok(), w + ": a written bundle does not read back: " + back.status().ToString());
  CheckSame(experiment, *back, w + ": bundle written and read back");

  store::ExperimentStore& store = MemoryStore();
  const Status imported = store.Import(experiment);
  Require(imported.ok(), w + ": the store refuses an accepted experiment: " + imported.ToString());
  auto loaded = store.Load(experiment.info.name);
  Require(loaded.ok(), w + ": the store does not load what it imported: " + loaded.status().ToString());
  CheckSame(experiment, *loaded, w + ": stored and loaded");
  Require(store.Delete(experiment.info.name).ok(), w + ": the store cannot delete what it imported");
}

}  // namespace ts::fuzz
