// The checks the analysis requests share (analysis_requests.cpp, comparison_requests.cpp): their
// fields, points and dose choices, each refusal naming its request field. Internal to ts_service.
#pragma once

#include <fmt/format.h>

#include <string>
#include <vector>

#include "request_fields.h"
#include "ts/core/analysis.h"
#include "ts/core/query_checks.h"
#include "ts/service/analysis_requests.h"
#include "ts/service/convert_queries.h"
#include "ts/service/query_limits.h"

namespace ts::service {

inline std::string Short(double v) { return fmt::format("{:g}", v); }

// The model of the experiment a request names (`field`), by its interpolation method.
inline Result<FieldModelCache::Entry> ModelOf(const ModelLookup& lookup, const std::string& name,
                                              const std::string& method, const std::string& field) {
  auto m = ToMethod(method);
  if (!m.ok()) return m.status();
  return lookup(name, *m, field);
}

// The two models of a request comparing experiment_a with experiment_b.
struct ModelPair {
  FieldModelCache::Entry a, b;
};
template <typename Request>
Result<ModelPair> ModelsOf(const ModelLookup& lookup, const Request& request) {
  auto a = ModelOf(lookup, request.experiment_a(), request.method(), "experiment_a");
  if (!a.ok()) return a.status();
  auto b = ModelOf(lookup, request.experiment_b(), request.method(), "experiment_b");
  if (!b.ok()) return b.status();
  return ModelPair{*a, *b};
}

inline Result<std::vector<core::AnalysisField>> AnalysisFields(
    const google::protobuf::RepeatedPtrField<std::string>& names, const std::string& field) {
  if (names.empty()) return Status::InvalidArgument("no field requested", field);
  std::vector<core::AnalysisField> out;
  for (const std::string& name : names) {
    auto f = core::ParseAnalysisField(name, field);
    if (!f.ok()) return f.status();
    out.push_back(*f);
  }
  return out;
}

inline Result<std::vector<core::Vec3>> AnalysisPoints(
    const google::protobuf::RepeatedPtrField<::tunnelsight::v1::Vec3>& points, const core::Tunnel& tunnel,
    const std::string& field) {
  const auto n = static_cast<std::size_t>(points.size());
  if (n == 0) return Status::InvalidArgument("no point given", field);
  if (n > kMaxAnalysisPoints) return TooMany(n, kMaxAnalysisPoints, "points", field);
  std::vector<core::Vec3> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3 p = FromVec(points[static_cast<int>(i)]);
    TS_RETURN_IF_ERROR(core::CheckInside(tunnel, p, core::kPointToleranceM, "point " + std::to_string(i + 1), field));
    out.push_back(p);
  }
  return out;
}

inline Result<core::DoseOptions> DoseOptionsOf(const std::string& mode, const std::string& activity) {
  core::DoseOptions out;
  auto m = Choose(mode, core::kDoseModeNames, out.mode, "mode");
  if (!m.ok()) return m.status();
  out.mode = *m;
  auto a = Choose(activity, core::kActivityNames, out.activity, "activity");
  if (!a.ok()) return a.status();
  out.activity = *a;
  return out;
}

}  // namespace ts::service
