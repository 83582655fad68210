// Fuzzes the FDS importer (import::ReadFds, ts/import/fds.h): the input file's namelists and the
// device CSV. Input: CASE.fds, a NUL byte, then CASE_devc.csv; written to files and imported, the
// tunnel taken from the &MESH lines. A refusal must be one line naming one of the two files. What is
// accepted, notes included, must keep the importers' promises (experiment_checks.h).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "experiment_checks.h"
#include "fuzz_support.h"
#include "ts/import/fds.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path fds = ts::fuzz::ScratchDir() / "fuzz_case.fds";
  static const std::filesystem::path devc = ts::fuzz::ScratchDir() / "fuzz_case_devc.csv";
  const auto parts = ts::fuzz::SplitParts(data, size, 2);
  ts::fuzz::WriteFile(fds, parts[0]);
  ts::fuzz::WriteFile(devc, parts.size() > 1 ? parts[1] : std::string_view());
  auto imported = ts::import::ReadFds(fds, devc, {});
  if (!imported.ok()) {
    const std::string m = imported.status().message();
    ts::fuzz::Require(m.find('\n') == std::string::npos, "an FDS error is more than one line: " + m);
    ts::fuzz::Require(m.find(fds.string()) != std::string::npos || m.find(devc.string()) != std::string::npos,
                      "an FDS error names neither file: " + m);
    return 0;
  }
  ts::fuzz::CheckAcceptedExperiment(imported->experiment, "fds");
  ts::fuzz::CheckNotes(imported->notes, "fds");
  return 0;
}
