#include "analysis_commands.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis_output.h"
#include "questions.h"

namespace ts::cli {
namespace {

const std::string* Option(const Arguments& a, const std::string& name) {
  auto it = a.options.find(name);
  return it == a.options.end() ? nullptr : &it->second;
}

Result<std::optional<double>> OptionalNumber(const Arguments& a, const std::string& name) {
  const std::string* v = Option(a, name);
  if (!v) return std::optional<double>();
  auto n = NumberArgument(name, *v);
  if (!n.ok()) return n.status();
  return std::optional<double>(*n);
}

Result<client::TimeSpan> SpanOf(const Arguments& a) {
  client::TimeSpan span;
  auto from = OptionalNumber(a, "from");
  if (!from.ok()) return from.status();
  auto to = OptionalNumber(a, "to");
  if (!to.ok()) return to.status();
  auto every = OptionalNumber(a, "every");
  if (!every.ok()) return every.status();
  span.from_s = *from;
  span.to_s = *to;
  if (*every) {
    if (!(**every > 0)) return Status::InvalidArgument("--every: must be a positive number of seconds");
    span.every_s = **every;
  }
  return span;
}

std::vector<std::string> List(const Arguments& a, const std::string& name, std::vector<std::string> fallback) {
  const std::string* v = Option(a, name);
  if (!v) return fallback;
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= v->size();) {
    const std::size_t end = std::min(v->find(',', start), v->size());
    out.push_back(v->substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::array<double, 3> Arr(const core::Vec3& p) { return {p.x, p.y, p.z}; }

std::string OptionText(const Arguments& a, const std::string& name) {
  const std::string* v = Option(a, name);
  return v ? *v : std::string();
}

Result<client::ExperimentMetadata> Metadata(ClientSource& source, client::Client& c, const std::string& name) {
  auto m = c.GetMetadata(name);
  if (!m.ok()) return source.Failure(m.status());
  return m;
}

// The span, the interpolation method and the dose's choices of a history or front request.
template <typename Request>
Status ReadSpanAndChoices(const Arguments& a, Request& r) {
  auto span = SpanOf(a);
  if (!span.ok()) return span.status();
  r.times = *span;
  r.method = OptionText(a, "method");
  r.mode = OptionText(a, "mode");
  r.activity = OptionText(a, "activity");
  return Status::Ok();
}

// Asks `r` of the connection with `ask` and prints the answer with `print`, which also gets the
// experiment's ignition time.
template <typename Request, typename Ask, typename Print>
Status AskAndPrint(ClientSource& source, client::Client& c, const Request& r, Ask ask, Print print) {
  auto meta = Metadata(source, c, r.experiment);
  if (!meta.ok()) return meta.status();
  auto answer = (c.*ask)(r);
  if (!answer.ok()) return source.Failure(answer.status());
  print(*answer, meta->ignition_s);
  return Status::Ok();
}

Status History(const Arguments& a, ClientSource& source, client::Client& c, std::ostream& out) {
  client::HistoryRequest r;
  r.experiment = a.positional.at(0);
  const std::string* at = Option(a, "at");
  if (!at) return Status::InvalidArgument("--at is required");
  auto points = PointsArgument("at", *at);
  if (!points.ok()) return points.status();
  for (const auto& p : *points) r.points.push_back(Arr(p));
  r.fields = List(a, "fields", {"temperature"});
  TS_RETURN_IF_ERROR(ReadSpanAndChoices(a, r));
  return AskAndPrint(source, c, r, &client::Client::History, [&](const client::HistoryResult& h, double ignition_s) {
    PrintHistory(r, h, ignition_s, a.flags.count("json") > 0, out);
  });
}

Status Line(const Arguments& a, ClientSource& source, client::Client& c, std::ostream& out) {
  client::ProbeRequest r;
  r.experiment = a.positional.at(0);
  auto from =
      Option(a, "from") ? PointArgument("from", *Option(a, "from")) : Status::InvalidArgument("--from is required");
  if (!from.ok()) return from.status();
  auto to = Option(a, "to") ? PointArgument("to", *Option(a, "to")) : Status::InvalidArgument("--to is required");
  if (!to.ok()) return to.status();
  auto n = OptionalNumber(a, "n");
  if (!n.ok()) return n.status();
  const double count = n->value_or(101);
  if (!(count >= 2 && count <= 10'000 && count == std::floor(count)))
    return Status::InvalidArgument("--n: must be a whole number of points, 2 .. 10000");
  const auto t = OptionalNumber(a, "t");
  if (!t.ok()) return t.status();
  if (!*t) return Status::InvalidArgument("--t is required");
  r.time_s = **t;
  for (int i = 0; i < static_cast<int>(count); ++i) {
    const double f = i / (count - 1);
    r.points.push_back(
        {from->x + f * (to->x - from->x), from->y + f * (to->y - from->y), from->z + f * (to->z - from->z)});
  }
  r.fields = List(a, "fields", {"temperature"});
  r.method = OptionText(a, "method");
  return AskAndPrint(source, c, r, &client::Client::Probe, [&](const client::ProbeResult& p, double ignition_s) {
    PrintLine(r, p, ignition_s, a.flags.count("json") > 0, out);
  });
}

Status Front(const Arguments& a, ClientSource& source, client::Client& c, std::ostream& out) {
  client::FrontRequest r;
  r.experiment = a.positional.at(0);
  r.field = Option(a, "field") ? *Option(a, "field") : "temperature";
  auto level = OptionalNumber(a, "level");
  if (!level.ok()) return level.status();
  if (!*level) return Status::InvalidArgument("--level is required");
  r.level = **level;
  auto y = OptionalNumber(a, "y");
  if (!y.ok()) return y.status();
  r.y_m = *y;
  auto z = OptionalNumber(a, "z");
  if (!z.ok()) return z.status();
  r.z_m = *z;
  auto nx = OptionalNumber(a, "nx");
  if (!nx.ok()) return nx.status();
  if (*nx) {
    if (!(**nx >= 2 && **nx <= 1e6 && **nx == std::floor(**nx)))
      return Status::InvalidArgument("--nx: must be a whole number of points, at least 2");
    r.nx = static_cast<int>(**nx);
  }
  TS_RETURN_IF_ERROR(ReadSpanAndChoices(a, r));
  const FrontFormat format = a.flags.count("json")       ? FrontFormat::kJson
                             : a.flags.count("arrivals") ? FrontFormat::kArrivalsCsv
                             : a.flags.count("csv")      ? FrontFormat::kCsv
                                                         : FrontFormat::kText;
  return AskAndPrint(source, c, r, &client::Client::Front, [&](const client::FrontResult& f, double ignition_s) {
    PrintFront(r, f, ignition_s, format, out);
  });
}

Status Compare(const Arguments& a, ClientSource& source, client::Client& c, std::ostream& out) {
  client::CompareRequest r;
  r.experiment_a = a.positional.at(0);
  r.experiment_b = a.positional.at(1);
  r.quantities = List(a, "quantities", {});
  r.sensor_ids = List(a, "sensors", {});
  if (const std::string* at = Option(a, "at")) {
    auto points = PointsArgument("at", *at);
    if (!points.ok()) return points.status();
    for (const auto& p : *points) r.points.push_back(Arr(p));
  }
  auto span = SpanOf(a);
  if (!span.ok()) return span.status();
  r.times = *span;
  auto shift = OptionalNumber(a, "shift");
  if (!shift.ok()) return shift.status();
  r.time_shift_s = shift->value_or(0);
  r.froude = a.flags.count("froude") > 0;
  r.method = OptionText(a, "method");
  auto band = OptionalNumber(a, "band-pct");
  if (!band.ok()) return band.status();
  const double band_pct = band->value_or(20);
  if (!(band_pct > 0 && band_pct < 100)) return Status::InvalidArgument("--band-pct: must be between 0 and 100");
  const std::string* plot = Option(a, "plot");
  auto result = c.Compare(r);
  if (!result.ok()) return source.Failure(result.status());
  const CompareFormat format = a.flags.count("json")  ? CompareFormat::kJson
                               : a.flags.count("csv") ? CompareFormat::kCsv
                                                      : CompareFormat::kText;
  PrintCompare(r, *result, format, out);
  if (plot) return WriteComparePlot(r, *result, band_pct, *plot);
  return Status::Ok();
}

// The time options each command has.
std::vector<std::string> TimeOptions(std::string_view command) {
  if (command == "probe" || command == "visibility" || command == "line") return {"t"};
  if (command == "dose") return {"start", "from", "to"};
  if (command == "sweep" || command == "history" || command == "front") return {"from", "to"};
  return {};
}

}  // namespace

bool IsAnalysisCommand(std::string_view c) { return c == "history" || c == "line" || c == "front" || c == "compare"; }

Status RunAnalysisCommand(const Arguments& args, ClientSource& source, std::ostream& out) {
  auto c = source.Connection();
  if (!c.ok()) return c.status();
  if (args.command == "history") return History(args, source, **c, out);
  if (args.command == "line") return Line(args, source, **c, out);
  if (args.command == "front") return Front(args, source, **c, out);
  return Compare(args, source, **c, out);
}

Result<Arguments> ResolveSinceIgnition(const Arguments& args, ClientSource& source) {
  if (args.flags.count("since-ignition") == 0) return args;
  auto c = source.Connection();
  if (!c.ok()) return c.status();
  auto meta = Metadata(source, **c, args.positional.at(0));
  if (!meta.ok()) return meta.status();
  Arguments out = args;
  for (const std::string& name : TimeOptions(args.command)) {
    auto it = out.options.find(name);
    if (it == out.options.end()) continue;
    auto v = NumberArgument(name, it->second);
    if (!v.ok()) return v.status();
    it->second = fmt::format("{}", *v + meta->ignition_s);  // shortest text that reads back the same
  }
  return out;
}

}  // namespace ts::cli
