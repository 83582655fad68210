#include "command_table.h"

namespace ts::cli {
namespace {

// Options several commands share, worded once.
const OptionSpec kJson{"json", "", "the answer as JSON (docs/cli.md)"};
const OptionSpec kMethod{"method", "M", "interpolation: trend (default), pile, idw, rbf or delaunay"};
const OptionSpec kTime{"t", "T", "the experiment time in seconds"};
const OptionSpec kRoute{"route", "FILE", "the escape route: CSV or JSON waypoints (docs/cli.md)"};
const OptionSpec kMode{"mode", "seed|fds", "the dose model (default seed)"};
const OptionSpec kActivity{"activity", "rest|light|heavy", "the walker's breathing (default light)"};
const OptionSpec kRule{"rule", "trapezoid|seed-samples", "how the dose is summed (default trapezoid)"};
const OptionSpec kBand{"band", "S", "the FED band with every input moved by S error estimates (default 1)"};
const OptionSpec kNoBand{"no-band", "", "no FED band"};
const OperandSpec kName{"NAME", "the experiment"};

}  // namespace

const std::vector<CommandSpec>& Commands() {
  static const std::vector<CommandSpec> kCommands = {
      {"import",
       "BUNDLE_DIR [--replace] [--json] | import --fds CASE.fds CASE_devc.csv [--tunnel L,W,H] [--name NAME] "
       "[--scale full|model --scale-factor N]",
       "imports an experiment bundle, or an FDS case (--fds, with --db only)",
       {{"SOURCE", "the bundle's folder; with --fds the case's CASE.fds"},
        {"DEVC", "with --fds: the case's device output CASE_devc.csv"}},
       1,
       {{"fds", "", "import an FDS case"},
        {"replace", "", "replace the experiment of the same name (with --server, role admin)"},
        kJson,
        {"tunnel", "L,W,H", "with --fds: the tunnel's length, width and height in metres"},
        {"name", "NAME", "with --fds: the experiment's name"},
        {"scale", "full|model", "with --fds: a full-scale case (default) or a model"},
        {"scale-factor", "N", "with --scale model: the model is 1:N"}},
       true},
      {"list", "[--json]", "the stored experiments", {}, 0, {kJson}, true},
      {"info", "NAME [--json]", "an experiment's metadata and sensors", {kName}, 1, {kJson}, true},
      {"delete", "NAME [--json]", "removes an experiment and everything it owns", {kName}, 1, {kJson}, true},
      {"export", "NAME DIR", "writes a bundle that imports back to identical series",
       {kName, {"DIR", "the folder the bundle is written to"}}, 2, {}},
      {"probe",
       "NAME --t T --at x,y,z[;x,y,z...] [--fields f1,f2...] [--method trend|pile|idw|rbf|delaunay] [--json]",
       "field values at points",
       {kName},
       1,
       {kJson, kTime, {"at", "x,y,z[;x,y,z...]", "the points, in the tunnel's metres"},
        {"fields", "f1,f2...", "the fields (default temperature; docs/cli.md lists them)"}, kMethod},
       true},
      {"visibility", "NAME --t T --from x,y,z --dir dx,dy,dz [--method M] [--step S] [--json]",
       "how far one sees from a point in a direction",
       {kName},
       1,
       {kJson, kTime, {"from", "x,y,z", "the eye, in the tunnel's metres"}, {"dir", "dx,dy,dz", "the direction"},
        kMethod, {"step", "S", "the fixed-step integrator with steps of S metres instead of the exact one"}},
       true},
      {"dose",
       "NAME (--route FILE [--speed V --start T] | --at x,y,z --from T0 --to T1) [--mode seed|fds] "
       "[--activity rest|light|heavy] [--rule trapezoid|seed-samples] [--method M] [--band S | --no-band] [--json]",
       "the incapacitation dose walking a route, or standing at a point",
       {kName},
       1,
       {kJson, kNoBand, kRoute, {"speed", "V", "walk the route at V m/s (default: the route file's times)"},
        {"start", "T", "with --speed: leave at T s (default: the start of the record)"},
        {"at", "x,y,z", "stand at this point instead of walking"}, {"from", "T0", "with --at: from T0 s"},
        {"to", "T1", "with --at: until T1 s"}, kMode, kActivity, kRule, kMethod, kBand},
       true},
      {"sweep",
       "NAME --route FILE --speed V --from T0 --to T1 --every DT [--mode seed|fds] [--method M] [--band S | "
       "--no-band] [--json]",
       "the walk leaving at every start time from T0 to T1, and the latest safe departure",
       {kName},
       1,
       {kJson, kNoBand, kRoute, {"speed", "V", "walking speed in m/s"}, {"from", "T0", "the first departure (s)"},
        {"to", "T1", "the last departure (s)"}, {"every", "DT", "seconds between departures"}, kMode, kActivity, kRule,
        kMethod, kBand},
       true},
      {"series", "NAME SENSOR_ID [--json]", "one sensor's whole time series",
       {kName, {"SENSOR_ID", "the sensor"}}, 2, {kJson}, true},
  };
  return kCommands;
}

}  // namespace ts::cli
