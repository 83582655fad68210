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
const OptionSpec kSinceIgnition{"since-ignition", "", "the time options count from the experiment's ignition"};
const OptionSpec kFromTime{"from", "T0", "the first time (s; default the start of the record)"};
const OptionSpec kToTime{"to", "T1", "the last time (s; default the end of the record)"};
const OptionSpec kEvery{"every", "DT", "seconds between times (default: the experiment's own sample times)"};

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
        {"fields", "f1,f2...", "the fields (default temperature; docs/cli.md lists them)"}, kMethod, kSinceIgnition},
       true},
      {"visibility", "NAME --t T --from x,y,z --dir dx,dy,dz [--method M] [--step S] [--json]",
       "how far one sees from a point in a direction",
       {kName},
       1,
       {kJson, kTime, {"from", "x,y,z", "the eye, in the tunnel's metres"}, {"dir", "dx,dy,dz", "the direction"},
        kMethod, {"step", "S", "the fixed-step integrator with steps of S metres instead of the exact one"},
        kSinceIgnition},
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
        {"to", "T1", "with --at: until T1 s"}, kMode, kActivity, kRule, kMethod, kBand, kSinceIgnition},
       true},
      {"sweep",
       "NAME --route FILE --speed V --from T0 --to T1 --every DT [--mode seed|fds] [--method M] [--band S | "
       "--no-band] [--json]",
       "the walk leaving at every start time from T0 to T1, and the latest safe departure",
       {kName},
       1,
       {kJson, kNoBand, kRoute, {"speed", "V", "walking speed in m/s"}, {"from", "T0", "the first departure (s)"},
        {"to", "T1", "the last departure (s)"}, {"every", "DT", "seconds between departures"}, kMode, kActivity, kRule,
        kMethod, kBand, kSinceIgnition},
       true},
      {"series", "NAME SENSOR_ID [--json]", "one sensor's whole time series",
       {kName, {"SENSOR_ID", "the sensor"}}, 2, {kJson}, true},
      {"history",
       "NAME --at x,y,z[;x,y,z...] [--from T0 --to T1 --every DT] [--fields f1,f2...] [--method M] "
       "[--mode seed|fds --activity A] [--since-ignition] [--json]",
       "every field at points over time, as CSV (a header with units)",
       {kName},
       1,
       {kJson, {"at", "x,y,z[;x,y,z...]", "the points, in the tunnel's metres"},
        {"fields", "f1,f2...", "the fields (default temperature), or fed: the dose of a person standing there"},
        kFromTime, kToTime, kEvery, kMethod, kMode, kActivity, kSinceIgnition},
       true},
      {"line",
       "NAME --from x,y,z --to x,y,z [--n N] --t T [--fields f1,f2...] [--method M] [--since-ignition] [--json]",
       "every field along a straight line at one time, as CSV",
       {kName},
       1,
       {kJson, {"from", "x,y,z", "the line's first point"}, {"to", "x,y,z", "its last point"},
        {"n", "N", "points along it, ends included (default 101, at most 10000)"}, kTime,
        {"fields", "f1,f2...", "the fields (default temperature)"}, kMethod, kSinceIgnition},
       true},
      {"front",
       "NAME [--field F] --level L [--y Y] [--z Z] [--nx N] [--from T0 --to T1 --every DT] [--method M] "
       "[--since-ignition] [--csv | --arrivals | --json]",
       "where a field passes a level along the tunnel over time: the smoke front and back-layering",
       {kName},
       1,
       {kJson, {"csv", "", "the front per time as CSV"}, {"arrivals", "", "when each point is first reached, as CSV"},
        {"field", "F", "temperature (default), visibility, extinction, optical_density, o2, co, co2 or fed"},
        {"level", "L", "the level, in the field's unit (visibility and o2: reached below it)"},
        {"y", "Y", "the line's y in metres (default 0)"},
        {"z", "Z", "its height (default 0.9 of the tunnel's; visibility and fed: 1.8 m full scale)"},
        {"nx", "N", "points along the tunnel (default one per quarter tunnel height)"}, kFromTime, kToTime, kEvery,
        kMethod, kMode, kActivity, kSinceIgnition},
       true},
      {"compare",
       "A B [--quantities q1,q2...] [--sensors id1,id2... | --at x,y,z[;...] [--from T0 --to T1 --every DT]] "
       "[--shift S] [--froude] [--method M] [--plot FILE.png [--band-pct P]] [--csv | --json]",
       "experiment A (measured) against B (an FDS case or another test) at A's sensors, on time since ignition",
       {{"A", "the measured experiment: its sensors give the places"}, {"B", "the experiment compared with it"}},
       2,
       {kJson, {"csv", "", "one row per comparison, as CSV"},
        {"quantities", "q1,q2...", "temperature, o2, co, co2, optical_density, extinction (default: those both measure)"},
        {"sensors", "id1,id2...", "only these of A's sensors"},
        {"at", "x,y,z[;x,y,z...]", "compare at these points instead of A's sensors (A's metres)"},
        {"from", "T0", "with --at: the first time since ignition (default 0)"},
        {"to", "T1", "with --at: the last (default the end of A's record)"},
        {"every", "DT", "with --at: seconds between times (default 10)"},
        {"shift", "S", "move B later by S seconds"},
        {"froude", "", "map between scales by Froude scaling (default: by each tunnel's size, times 1:1)"}, kMethod,
        {"plot", "FILE.png", "also draw the peaks, B against A, with the +-P % band"},
        {"band-pct", "P", "the band of the plot in percent (default 20)"}},
       true},
  };
  return kCommands;
}

}  // namespace ts::cli
