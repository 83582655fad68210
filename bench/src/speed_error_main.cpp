// ts_bench_speed_error: the speed-against-error tables of docs/bench/speed-vs-error.md. Runs every
// study on one thread and writes CSV tables into --out, plus the interpolation cases for the SciPy
// peer into --cases. bench/run drives it; see bench/README.md for the arguments.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "case_dump.h"
#include "datasets.h"
#include "encoding_bench.h"
#include "gas_bench.h"
#include "interpolation_bench.h"
#include "route_dose_bench.h"
#include "table.h"
#include "visibility_bench.h"

namespace fs = std::filesystem;

namespace {

struct Args {
  fs::path out, cases, memorial, fds_input, fds_devc;
  bool fds_full = false;
  double budget_s = 0.4;
  std::string only;  // run one study: interpolation, visibility, route, encoding, gases
};

constexpr std::string_view kUsage =
    "usage: ts_bench_speed_error --out DIR --cases DIR --memorial BUNDLE_DIR --fds-input FILE.fds\n"
    "                            --fds-devc FILE_devc.csv [--fds-full] [--budget SECONDS]\n"
    "                            [--only interpolation|visibility|route|encoding|gases]\n";

std::optional<Args> Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--fds-full") {
      a.fds_full = true;
      continue;
    }
    if (i + 1 >= argc) return std::nullopt;
    const char* value = argv[++i];
    if (flag == "--out") a.out = value;
    else if (flag == "--cases") a.cases = value;
    else if (flag == "--memorial") a.memorial = value;
    else if (flag == "--fds-input") a.fds_input = value;
    else if (flag == "--fds-devc") a.fds_devc = value;
    else if (flag == "--only") a.only = value;
    else if (flag == "--budget") {
      try {
        a.budget_s = std::stod(value);
      } catch (...) {
        return std::nullopt;
      }
    } else {
      return std::nullopt;
    }
  }
  if (a.out.empty() || a.cases.empty() || a.memorial.empty() || a.fds_input.empty() || a.fds_devc.empty())
    return std::nullopt;
  return a;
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
  const auto args = Parse(argc, argv);
  if (!args) {
    std::fputs(kUsage.data(), stderr);
    return 2;
  }
  std::error_code ec;
  fs::create_directories(args->out, ec);
  if (ec) return Fail(ts::Status::IoError(args->out.string() + ": " + ec.message()));
  auto memorial = LoadMemorial(args->memorial);
  if (!memorial.ok()) return Fail(memorial.status());
  auto fds = LoadFds(args->fds_input, args->fds_devc, args->fds_full);
  if (!fds.ok()) return Fail(fds.status());
  auto dump = CaseDump::Create(args->cases);
  if (!dump.ok()) return Fail(dump.status());

  {
    Table meta(args->out / "meta.csv", {"key", "value"});
    meta.Row({"compiler", TS_BENCH_COMPILER});
    meta.Row({"build_type", TS_BENCH_BUILD_TYPE});
    meta.Row({"memorial", args->memorial.string()});
    meta.Row({"fds_source", fds->source});
    meta.Row({"fds_full_lattice", fds->full_lattice ? "1" : "0"});
    meta.Row({"fds_thermocouples", std::to_string(fds->experiment.sensors.size())});
    meta.Row({"fds_truth_devices", std::to_string(fds->truth.size())});
    meta.Row({"budget_s", Num(args->budget_s)});
  }
  TimingBudget budget;
  budget.budget_s = args->budget_s;

  auto wanted = [&](std::string_view study) { return args->only.empty() || args->only == study; };
  Table frames(args->out / "interpolation.csv", {"dataset", "case", "method", "grid_label", "cells", "fields",
                                                 "sensors", "median_ms", "min_ms", "wall_ms", "repeats", "rms", "max", "n_scored",
                                                 "worst_at"});
  Table lopo(args->out / "lopo.csv", {"pile_x_m", "time_s", "method", "n", "sum_sq", "max_abs"});
  Table lopo_time(args->out / "lopo_time.csv", {"method", "cases", "ms_median", "ms_min", "wall_ms", "repeats"});
  Table derived(args->out / "derived.csv", {"dataset", "time_s", "method", "field", "n", "rms", "max", "truth_mean"});
  Table triangulation(args->out / "triangulation.csv",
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

  Table rays(args->out / "visibility.csv", {"integrator", "step_m", "rays", "us_per_ray_median", "us_per_ray_min",
                                            "repeats", "rms_m", "max_m", "reasons", "worst_ray", "worst_exact_m",
                                            "worst_fixed_m", "worst_on_step_boundary"});
  Table single(args->out / "visibility_single.csv",
               {"what", "integrator", "step_m", "cells", "us_median", "us_min", "repeats"});
  if (wanted("visibility")) {
    Progress("visibility");
    if (auto s = RunVisibility(*memorial, budget, {&rays, &single}); !s.ok()) return Fail(s);
  }

  Table steps(args->out / "route_dose.csv", {"rule", "max_step_s", "steps", "ms_median", "ms_min", "repeats", "fed",
                                             "fed_rel_error", "t03_s", "t03_error_s", "t1_s", "t1_error_s"});
  Table route(args->out / "route_1km.csv", {"what", "steps", "ms_median", "ms_min", "wall_ms", "repeats"});
  if (wanted("route")) {
    Progress("route dose");
    if (auto s = RunRouteDose(*memorial, budget, {&steps, &route}); !s.ok()) return Fail(s);
  }

  Table encoding(args->out / "encoding.csv", {"field", "encoding", "values", "bytes", "min", "max", "worst_error",
                                              "stated_bound", "encode_ms", "decode_ms"});
  if (wanted("encoding")) {
    Progress("frame encoding");
    if (auto s = RunEncoding(*memorial, budget, encoding); !s.ok()) return Fail(s);
  }

  if (wanted("gases")) {
    Progress("measured gases");
    if (auto s = RunGases(*memorial, *fds, args->fds_devc, args->out, budget); !s.ok()) return Fail(s);
  }

  for (const Table* t : {&frames, &lopo, &lopo_time, &derived, &triangulation, &rays, &single, &steps, &route, &encoding})
    if (!t->ok()) return Fail(ts::Status::IoError(args->out.string() + ": a results table could not be written"));
  Progress("done");
  return 0;
}
