// Fuzzes the bundle importer (import::ReadBundle, ts/import/bundle.h): experiment.toml and each CSV
// it reads. Input: the files of a bundle separated by NUL bytes, in the order experiment.toml,
// sensors.csv, readings.csv, signals.csv (three parts: no signals.csv); they are written into a
// bundle folder and imported. A refusal must be one line naming a bundle file. What is accepted
// must keep the importers' promises (experiment_checks.h).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "experiment_checks.h"
#include "fuzz_support.h"
#include "ts/import/bundle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const char* const kFiles[] = {"experiment.toml", "sensors.csv", "readings.csv", "signals.csv"};
  static const fs::path dir = ts::fuzz::ScratchDir() / "bundle";
  fs::create_directories(dir);
  const auto parts = ts::fuzz::SplitParts(data, size, 4);
  for (std::size_t i = 0; i < 4; ++i) {
    if (i < parts.size()) {
      ts::fuzz::WriteFile(dir / kFiles[i], parts[i]);
    } else {
      fs::remove(dir / kFiles[i]);
    }
  }
  auto experiment = ts::import::ReadBundle(dir);
  if (!experiment.ok()) {
    const std::string m = experiment.status().message();
    ts::fuzz::Require(m.find('\n') == std::string::npos, "a bundle error is more than one line: " + m);
    ts::fuzz::Require(m.find(dir.string()) != std::string::npos, "a bundle error names no bundle file: " + m);
    return 0;
  }
  ts::fuzz::CheckAcceptedExperiment(*experiment, "bundle");
  return 0;
}
