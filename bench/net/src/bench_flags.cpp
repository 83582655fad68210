#include "bench_flags.h"

#include <CLI/CLI.hpp>

#include "ts/cmdline/values.h"

namespace ts::bench {

void DeclareCommonFlags(CLI::App& app, CommonFlags& flags, double& measure_s) {
  using cmdline::AddOption;
  AddOption(app, "--out", "FILE", flags.out, cmdline::Verbatim(), "also write the report to FILE");
  AddOption(app, "--commit", "TEXT", flags.commit, cmdline::Verbatim(), "the commit the report names");
  AddOption(app, "--server", "BINARY", flags.server, cmdline::Verbatim(), "the tunnelsight-server to start");
  AddOption(app, "--bundle", "DIR", flags.bundle, cmdline::Verbatim(), "the sample the database is made from");
  AddOption(
      app, "--measure-s", "S",
      [&measure_s](std::string_view text) {
        const auto s = cmdline::ParseNumber(text);
        if (!s || *s <= 0 || *s > 600) return cmdline::NotA(text, "a number of seconds above 0, at most 600");
        measure_s = *s;
        return Status::Ok();
      },
      "the measured interval of each phase");
  app.add_flag("--keep", flags.keep, "keep the temporary folder (database, server log)");
}

}  // namespace ts::bench
