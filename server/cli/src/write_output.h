// The printers of `import` and `delete`, readable or with `json` the contract of docs/cli.md, and
// the upload progress line. Printers are pure functions of their arguments (they only write to
// `out`); a ProgressLine belongs to one upload on one thread.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "ts/store/experiment_store.h"

namespace ts::cli {

// `where` is "into FILE" or "on HOST:PORT"; notes are the importer's or the server's.
void PrintImported(const store::ExperimentSummary& experiment, const std::vector<std::string>& notes,
                   const std::string& where, bool json, std::ostream& out);
void PrintDeleted(const std::string& name, bool json, std::ostream& out);

// "uploading memorial-615b: 3.2 / 10.4 MB (31 %)" on `err`. On a terminal the line is rewritten in
// place on every update; elsewhere (a log, a pipe) a line is written at each further tenth of the
// bundle, so a large upload does not flood the log. Finish ends the line.
class ProgressLine {
 public:
  ProgressLine(std::string name, std::ostream& err, bool terminal) : name_(std::move(name)), err_(err), terminal_(terminal) {}
  void Update(std::uint64_t sent, std::uint64_t total);
  void Finish();

  // The line's text for `sent` of `total` bytes: MB with one decimal (kB below 1 MB).
  static std::string Text(const std::string& name, std::uint64_t sent, std::uint64_t total);

 private:
  std::string name_;
  std::ostream& err_;
  bool terminal_;
  int tenths_shown_ = -1;  // off a terminal: the last tenth a line was written for
  bool open_ = false;      // on a terminal: a line is being rewritten
};

}  // namespace ts::cli
