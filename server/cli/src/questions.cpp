#include "questions.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ts/import/route.h"

namespace ts::cli {
namespace {

using core::Vec3;

const std::string* Option(const Arguments& a, const std::string& name) {
  auto it = a.options.find(name);
  return it == a.options.end() ? nullptr : &it->second;
}

Result<double> RequiredNumber(const Arguments& a, const std::string& name) {
  const std::string* v = Option(a, name);
  if (!v) return Status::InvalidArgument("--" + name + " is required");
  return NumberArgument(name, *v);
}

Result<Vec3> ParseVec3(const std::string& flag, std::string_view text) {
  double c[3];
  for (int i = 0; i < 3; ++i) {
    const auto comma = text.find(',');
    if ((i < 2) != (comma != std::string_view::npos))
      return Status::InvalidArgument("--" + flag + ": expected x,y,z, got '" + std::string(text) + "'");
    auto v = NumberArgument(flag, text.substr(0, comma));
    if (!v.ok()) return v.status();
    c[i] = *v;
    text = i < 2 ? text.substr(comma + 1) : std::string_view();
  }
  return Vec3{c[0], c[1], c[2]};
}

Result<Vec3> RequiredVec3(const Arguments& a, const std::string& name) {
  const std::string* v = Option(a, name);
  if (!v) return Status::InvalidArgument("--" + name + " is required");
  return ParseVec3(name, *v);
}

Result<core::InterpolationMethod> Method(const Arguments& a) {
  const std::string* m = Option(a, "method");
  if (!m) return core::kDefaultInterpolationMethod;
  return core::ParseInterpolationMethod(*m);
}

// `text` split at `separator`, each piece given to `add`; stops at the first error.
template <typename F>
Status EachPiece(const std::string& text, char separator, F&& add) {
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    TS_RETURN_IF_ERROR(add(std::string_view(text).substr(start, end - start)));
    start = end + 1;
  }
  return Status::Ok();
}

// --option's value among `names`: "--mode: 'x' is not seed or fds" otherwise.
template <typename E, std::size_t N>
Result<E> Choice(const std::array<core::NamedChoice<E>, N>& names, const std::string& option, const std::string& text) {
  if (auto value = core::ParseChoice(names, text)) return *value;
  return Status::InvalidArgument("--" + option + ": '" + text + "' is not " + core::ChoiceList(names, " or "));
}

}  // namespace

Result<core::Vec3> PointArgument(const std::string& flag, std::string_view text) { return ParseVec3(flag, text); }

Result<std::vector<core::Vec3>> PointsArgument(const std::string& flag, const std::string& text) {
  std::vector<core::Vec3> out;
  TS_RETURN_IF_ERROR(EachPiece(text, ';', [&](std::string_view piece) {
    auto p = ParseVec3(flag, piece);
    if (!p.ok()) return p.status();
    out.push_back(*p);
    return Status::Ok();
  }));
  return out;
}

Result<ProbeQuestion> ProbeQuestionFrom(const Arguments& a) {
  ProbeQuestion q;
  q.experiment = a.positional.at(0);
  auto t = RequiredNumber(a, "t");
  if (!t.ok()) return t.status();
  q.t_s = *t;
  const std::string* at = Option(a, "at");
  if (!at) return Status::InvalidArgument("--at is required");
  auto points = PointsArgument("at", *at);
  if (!points.ok()) return points.status();
  q.points = std::move(*points);
  const std::string names = Option(a, "fields") ? *Option(a, "fields") : "temperature";
  TS_RETURN_IF_ERROR(EachPiece(names, ',', [&](std::string_view piece) {
    auto f = core::ParseField(piece);
    if (!f.ok()) return Status::InvalidArgument("--fields: " + f.status().message());
    q.fields.push_back(*f);
    return Status::Ok();
  }));
  auto method = Method(a);
  if (!method.ok()) return method.status();
  q.method = *method;
  return q;
}

Result<VisibilityQuestion> VisibilityQuestionFrom(const Arguments& a) {
  VisibilityQuestion q;
  q.experiment = a.positional.at(0);
  auto t = RequiredNumber(a, "t");
  if (!t.ok()) return t.status();
  q.t_s = *t;
  auto from = RequiredVec3(a, "from");
  if (!from.ok()) return from.status();
  q.from = *from;
  auto dir = RequiredVec3(a, "dir");
  if (!dir.ok()) return dir.status();
  q.direction = *dir;
  if (const std::string* s = Option(a, "step")) {
    auto step = NumberArgument("step", *s);
    if (!step.ok()) return step.status();
    if (!(*step > 0)) return Status::InvalidArgument("--step: must be positive");
    q.options.fixed_step_m = *step;
  }
  auto method = Method(a);
  if (!method.ok()) return method.status();
  q.method = *method;
  return q;
}

Result<DoseQuestion> DoseQuestionFrom(const Arguments& a) {
  DoseQuestion q;
  q.experiment = a.positional.at(0);
  const std::string* route = Option(a, "route");
  if (Option(a, "at") && a.command == "dose") {
    // A person standing at one point over a time range: a route of two timed waypoints.
    if (route || Option(a, "speed")) return Status::InvalidArgument("--at excludes --route and --speed");
    auto at = RequiredVec3(a, "at");
    if (!at.ok()) return at.status();
    auto from = RequiredNumber(a, "from");
    if (!from.ok()) return from.status();
    auto to = RequiredNumber(a, "to");
    if (!to.ok()) return to.status();
    if (*to < *from) return Status::InvalidArgument("--to: must not be before --from");
    q.route = {{*at, *from}, {*at, *to}};
  } else {
    if (!route) return Status::InvalidArgument("--route FILE (or --at x,y,z --from T0 --to T1) is required");
    auto waypoints = import::ReadRoute(*route);
    if (!waypoints.ok()) return waypoints.status();
    q.route = std::move(*waypoints);
  }
  if (const std::string* s = Option(a, "speed")) {
    auto speed = NumberArgument("speed", *s);
    if (!speed.ok()) return speed.status();
    q.speed_m_s = *speed;
  }
  if (const std::string* s = Option(a, "start")) {
    auto start = NumberArgument("start", *s);
    if (!start.ok()) return start.status();
    q.start_time_s = *start;
  }
  if (const std::string* m = Option(a, "mode")) {
    auto mode = Choice(core::kDoseModeNames, "mode", *m);
    if (!mode.ok()) return mode.status();
    q.dose.mode = *mode;
  }
  if (const std::string* m = Option(a, "activity")) {
    auto activity = Choice(core::kActivityNames, "activity", *m);
    if (!activity.ok()) return activity.status();
    q.dose.activity = *activity;
  }
  if (const std::string* m = Option(a, "rule")) {
    auto rule = Choice(core::kDoseRuleNames, "rule", *m);
    if (!rule.ok()) return rule.status();
    q.rule = *rule;
  }
  if (const std::string* b = Option(a, "band")) {
    auto sigmas = NumberArgument("band", *b);
    if (!sigmas.ok()) return sigmas.status();
    if (!(*sigmas >= 0) || !std::isfinite(*sigmas)) return Status::InvalidArgument("--band: must be a number >= 0");
    q.band_sigmas = *sigmas;
  }
  if (a.flags.count("no-band")) {
    if (Option(a, "band")) return Status::InvalidArgument("--no-band excludes --band");
    q.band_sigmas.reset();
  }
  auto method = Method(a);
  if (!method.ok()) return method.status();
  q.method = *method;
  return q;
}

Result<SweepQuestion> SweepQuestionFrom(const Arguments& a) {
  SweepQuestion q;
  auto walk = DoseQuestionFrom(a);
  if (!walk.ok()) return walk.status();
  q.walk = std::move(walk).value();
  if (!q.walk.speed_m_s) return Status::InvalidArgument("--speed is required for sweep");
  auto from = RequiredNumber(a, "from");
  if (!from.ok()) return from.status();
  auto to = RequiredNumber(a, "to");
  if (!to.ok()) return to.status();
  auto every = RequiredNumber(a, "every");
  if (!every.ok()) return every.status();
  q.from_s = *from;
  q.to_s = *to;
  q.every_s = *every;
  return q;
}

SeriesQuestion SeriesQuestionFrom(const Arguments& a) { return {a.positional.at(0), a.positional.at(1)}; }

}  // namespace ts::cli
