// ts_bench_speed_error: the speed-against-error tables of docs/bench/speed-vs-error.md. Runs every
// study on one thread and writes CSV tables into --out, plus the interpolation cases for the SciPy
// peer into --cases. bench/run drives it; see bench/README.md for the arguments.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "case_dump.h"
#include "analysis_bench.h"
#include "datasets.h"
#include "encoding_bench.h"
#include "gas_bench.h"
#include "interpolation_bench.h"
#include "route_dose_bench.h"
#include "table.h"
#include "ts/cmdline/report.h"
#include "ts/cmdline/values.h"
#include "visibility_bench.h"

namespace fs = std::filesystem;

namespace {

struct Args {
  fs::path out, cases, memorial, fds_input, fds_devc;
  bool fds_full = false;
  double budget_s = 0.4;
  std::string only;  // run one study: interpolation, visibility, route, encoding, gases, analysis
};

void Declare(CLI::App& app, Args& a) {
  using ts::cmdline::AddOption;
  app.name("ts_bench_speed_error");
  app.description("The speed-against-error tables of docs/bench/speed-vs-error.md (bench/run drives it).");
  const auto path = ts::cmdline::Verbatim();
  AddOption(app, "--out", "DIR", a.out, path, "where the CSV tables go")->required();
  AddOption(app, "--cases", "DIR", a.cases, path, "where the interpolation cases for the SciPy peer go")->required();
  AddOption(app, "--memorial", "BUNDLE_DIR", a.memorial, path, "the Memorial 615B bundle")->required();
  AddOption(app, "--fds-input", "FILE.fds", a.fds_input, path, "the FDS case")->required();
  AddOption(app, "--fds-devc", "FILE_devc.csv", a.fds_devc, path, "its device output")->required();
  app.add_flag("--fds-full", a.fds_full, "the case's full lattice of devices");
  AddOption(app, "--budget", "SECONDS", a.budget_s, ts::cmdline::Number("a number of seconds"),
            "the time each measurement may take (default 0.4)");
  std::vector<std::pair<std::string, std::string>> studies;
  for (const char* s : {"interpolation", "visibility", "route", "encoding", "gases", "analysis"})
    studies.emplace_back(s, s);
  AddOption(app, "--only", "STUDY", a.only,
            ts::cmdline::OneOf(std::move(studies), "interpolation, visibility, route, encoding, gases or analysis"),
            "run one study: interpolation, visibility, route, encoding, gases or analysis");
}

int Fail(const ts::Status& s) {
  std::fprintf(stderr, "ts_bench_speed_error: %s\n", s.ToString().c_str());
  return 1;
}

void Progress(const char* what) {
  std::fprintf(stderr, "ts_bench_speed_error: %s\n", what);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ts::bench;
  Args args;
  const auto declare = [&args](CLI::App& app) { Declare(app, args); };
  if (auto code = ts::cmdline::ParseOrExit("ts_bench_speed_error", declare, argc, argv)) return *code;
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec) return Fail(ts::Status::IoError(args.out.string() + ": " + ec.message()));
  auto memorial = LoadMemorial(args.memorial);
  if (!memorial.ok()) return Fail(memorial.status());
  auto fds = LoadFds(args.fds_input, args.fds_devc, args.fds_full);
  if (!fds.ok()) return Fail(fds.status());
  auto dump = CaseDump::Create(args.cases);
  if (!dump.ok()) return Fail(dump.status());

  {
    Table meta(args.out / "meta.csv", {"key", "value"});
    meta.Row({"compiler", TS_BENCH_COMPILER});
    meta.Row({"build_type", TS_BENCH_BUILD_TYPE});
    meta.Row({"memorial", args.memorial.string()});
    meta.Row({"fds_source", fds->source});
    meta.Row({"fds_full_lattice", fds->full_lattice ? "1" : "0"});
    meta.Row({"fds_thermocouples", std::to_string(fds->experiment.sensors.size())});
    meta.Row({"fds_truth_devices", std::to_string(fds->truth.size())});
    meta.Row({"budget_s", Num(args.budget_s)});
  }
  TimingBudget budget;
  budget.budget_s = args.budget_s;

  auto wanted = [&](std::string_view study) { return args.only.empty() || args.only == study; };
  Table frames(args.out / "interpolation.csv", {"dataset", "case", "method", "grid_label", "cells", "fields",
                                                 "sensors", "median_ms", "min_ms", "wall_ms", "repeats", "rms", "max", "n_scored",
                                                 "worst_at"});
  Table lopo(args.out / "lopo.csv", {"pile_x_m", "time_s", "method", "n", "sum_sq", "max_abs"});
  Table lopo_time(args.out / "lopo_time.csv", {"method", "cases", "ms_median", "ms_min", "wall_ms", "repeats"});
  Table derived(args.out / "derived.csv", {"dataset", "time_s", "method", "field", "n", "rms", "max", "truth_mean"});
  Table triangulation(args.out / "triangulation.csv",
                      {"dataset", "sensors", "dimension", "ms_median", "ms_min", "repeats"});
  if (wanted("interpolation")) {
    const InterpolationBench ib{&*dump, budget, {&frames, &lopo, &lopo_time, &derived, &triangulation}};
    Progress("interpolation: analytic field");
    if (auto s = RunAnalytic(ib); !s.ok()) return Fail(s);
    Progress("interpolation: FDS lattice");
    if (auto s = RunFds(ib, *fds); !s.ok()) return Fail(s);
    Progress("interpolation: Memorial leave-one-pile-out and frames");
    if (auto s = RunLeaveOnePileOut(ib, *memorial); !s.ok()) return Fail(s);
    if (auto s = RunMemorialFrames(ib, *memorial); !s.ok()) return Fail(s);
  }

  Table rays(args.out / "visibility.csv", {"integrator", "step_m", "rays", "us_per_ray_median", "us_per_ray_min",
                                            "repeats", "rms_m", "max_m", "reasons", "worst_ray", "worst_exact_m",
                                            "worst_fixed_m", "worst_on_step_boundary"});
  Table single(args.out / "visibility_single.csv",
               {"what", "integrator", "step_m", "cells", "us_median", "us_min", "repeats"});
  if (wanted("visibility")) {
    Progress("visibility");
    if (auto s = RunVisibility(*memorial, budget, {&rays, &single}); !s.ok()) return Fail(s);
  }

  Table steps(args.out / "route_dose.csv", {"rule", "max_step_s", "steps", "ms_median", "ms_min", "repeats", "fed",
                                             "fed_rel_error", "t03_s", "t03_error_s", "t1_s", "t1_error_s"});
  Table route(args.out / "route_1km.csv", {"what", "steps", "ms_median", "ms_min", "wall_ms", "repeats"});
  if (wanted("route")) {
    Progress("route dose");
    if (auto s = RunRouteDose(*memorial, budget, {&steps, &route}); !s.ok()) return Fail(s);
  }

  Table encoding(args.out / "encoding.csv", {"field", "encoding", "values", "bytes", "min", "max", "worst_error",
                                              "stated_bound", "encode_ms", "decode_ms"});
  if (wanted("encoding")) {
    Progress("frame encoding");
    if (auto s = RunEncoding(*memorial, budget, encoding); !s.ok()) return Fail(s);
  }

  if (wanted("gases")) {
    Progress("measured gases");
    if (auto s = RunGases(*memorial, *fds, args.fds_devc, args.out, budget); !s.ok()) return Fail(s);
  }

  Table fronts(args.out / "front.csv", {"nx", "times", "ms_median", "ms_min", "repeats", "rms_error_m", "max_error_m",
                                         "compared", "downstream_speed_m_s", "upstream_speed_m_s"});
  Table histories(args.out / "history.csv", {"how", "values", "ms_median", "ms_min", "repeats", "rms_c", "max_c"});
  if (wanted("analysis")) {
    Progress("analysis: the front and histories");
    if (auto s = RunAnalysis(*memorial, budget, {&fronts, &histories}); !s.ok()) return Fail(s);
  }

  for (const Table* t : {&frames, &lopo, &lopo_time, &derived, &triangulation, &rays, &single, &steps, &route, &encoding,
                         &fronts, &histories})
    if (!t->ok()) return Fail(ts::Status::IoError(args.out.string() + ": a results table could not be written"));
  Progress("done");
  return 0;
}
