#include "ts/stream/scene_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace ts::stream {
namespace {

// A box may touch the tunnel's walls; rounding in a client's arithmetic must not push it out.
constexpr double kSlackM = 1e-6;
// Room in a keyframe message for everything but the values: header, grid, clock, field names.
constexpr std::size_t kKeyframeOverheadBytes = 4096;

std::string Num(double v) { return fmt::format("{:g}", v); }

bool Finite(const v1::Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::string Point(const v1::Vec3& v) { return "(" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + ")"; }

Status CheckFields(const v1::SceneSpec& spec, ScenePlan& plan) {
  if (spec.fields().empty()) return Status::InvalidArgument("a scene needs at least one field", "spec.fields");
  for (const std::string& name : spec.fields()) {
    auto field = core::ParseField(name);
    if (!field.ok()) return Status::InvalidArgument(field.status().message(), "spec.fields");
    if (std::find(plan.fields.begin(), plan.fields.end(), *field) != plan.fields.end()) {
      return Status::InvalidArgument("field '" + name + "' is asked for twice", "spec.fields");
    }
    plan.fields.push_back(*field);
  }
  plan.nearest_sensor = spec.nearest_sensor();
  return Status::Ok();
}

Status CheckEncoding(const v1::SceneSpec& spec, ScenePlan& plan) {
  auto encoding = proto::FromProto(spec.encoding());
  if (!encoding) {
    return Status::InvalidArgument(
        "unknown encoding " + std::to_string(spec.encoding()) + " (FLOAT32, QUANT16 or QUANT8)", "spec.encoding");
  }
  plan.encoding = *encoding;
  return Status::Ok();
}

struct Extent {
  core::Vec3 lo, hi;
};

// The region's corners, and the axis (0, 1, 2) a plane is normal to (-1: none).
Result<std::pair<Extent, int>> CheckRegion(const v1::SceneSpec& spec, const core::Tunnel& tunnel) {
  const Extent whole{{0, -tunnel.width_m / 2, 0}, {tunnel.length_m, tunnel.width_m / 2, tunnel.height_m}};
  if (spec.has_box()) {
    const v1::Box& box = spec.box();
    if (!Finite(box.lo_m())) return Status::InvalidArgument("the box's lo_m must be finite", "spec.box.lo_m");
    if (!Finite(box.hi_m())) return Status::InvalidArgument("the box's hi_m must be finite", "spec.box.hi_m");
    const core::Vec3 lo{box.lo_m().x(), box.lo_m().y(), box.lo_m().z()};
    const core::Vec3 hi{box.hi_m().x(), box.hi_m().y(), box.hi_m().z()};
    if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) {
      return Status::InvalidArgument(
          "the box's lo_m " + Point(box.lo_m()) + " exceeds its hi_m " + Point(box.hi_m()) + " on an axis", "spec.box");
    }
    if (!tunnel.Contains(lo, kSlackM)) {
      return Status::InvalidArgument("the box's lo_m " + Point(box.lo_m()) + " is outside the tunnel", "spec.box.lo_m");
    }
    if (!tunnel.Contains(hi, kSlackM)) {
      return Status::InvalidArgument("the box's hi_m " + Point(box.hi_m()) + " is outside the tunnel", "spec.box.hi_m");
    }
    return std::pair{Extent{lo, hi}, -1};
  }
  if (spec.has_plane()) {
    const v1::Plane& plane = spec.plane();
    const double p = plane.position_m();
    auto within = [&](double lo, double hi, const char* axis) -> Status {
      if (std::isfinite(p) && p >= lo - kSlackM && p <= hi + kSlackM) return Status::Ok();
      return Status::InvalidArgument(std::string("the plane's position ") + Num(p) + " m is outside the tunnel's " +
                                         axis + " extent [" + Num(lo) + ", " + Num(hi) + "]",
                                     "spec.plane.position_m");
    };
    Extent e = whole;
    int axis = -1;
    Status error;
    switch (plane.axis()) {
      case v1::AXIS_X:
        error = within(whole.lo.x, whole.hi.x, "x");
        e.lo.x = e.hi.x = std::clamp(p, whole.lo.x, whole.hi.x);
        axis = 0;
        break;
      case v1::AXIS_Y:
        error = within(whole.lo.y, whole.hi.y, "y");
        e.lo.y = e.hi.y = std::clamp(p, whole.lo.y, whole.hi.y);
        axis = 1;
        break;
      case v1::AXIS_Z:
        error = within(whole.lo.z, whole.hi.z, "z");
        e.lo.z = e.hi.z = std::clamp(p, whole.lo.z, whole.hi.z);
        axis = 2;
        break;
      default:
        return Status::InvalidArgument("a plane needs an axis (AXIS_X, AXIS_Y or AXIS_Z)", "spec.plane.axis");
    }
    if (!error.ok()) return error;
    return std::pair{e, axis};
  }
  return std::pair{whole, -1};
}

}  // namespace

std::size_t BytesPerValue(Encoding encoding) {
  switch (encoding) {
    case Encoding::kFloat32:
      return 4;
    case Encoding::kQuant16:
      return 2;
    case Encoding::kQuant8:
      return 1;
  }
  return 4;
}

std::size_t ScenePlan::value_bytes() const {
  return grid.size() * BytesPerValue(encoding) * (fields.size() + (nearest_sensor ? 1 : 0));
}

Result<ScenePlan> CheckSceneSpec(const v1::SceneSpec& spec, const core::Tunnel& tunnel, const SceneLimits& limits) {
  ScenePlan plan;
  plan.experiment = spec.experiment();
  if (Status e = CheckFields(spec, plan); !e.ok()) return e;
  if (!spec.method().empty()) {
    auto method = core::ParseInterpolationMethod(spec.method());
    if (!method.ok()) return Status::InvalidArgument(method.status().message(), "spec.method");
    plan.method = *method;
  }
  if (Status e = CheckEncoding(spec, plan); !e.ok()) return e;
  auto region = CheckRegion(spec, tunnel);
  if (!region.ok()) return region.status();
  const auto& [extent, plane_axis] = region.value();

  int n[3] = {spec.nx(), spec.ny(), spec.nz()};
  const char* names[3] = {"spec.nx", "spec.ny", "spec.nz"};
  int largest = -1;
  for (int a = 0; a < 3; ++a) {
    if (a == plane_axis) {
      n[a] = 1;
      continue;
    }
    if (n[a] < 1)
      return Status::InvalidArgument(std::string(names[a] + 5) + " must be >= 1, not " + std::to_string(n[a]),
                                     names[a]);
    if (largest < 0 || n[a] > n[largest]) largest = a;
  }
  const double points = static_cast<double>(n[0]) * n[1] * n[2];
  if (points > static_cast<double>(limits.max_points)) {
    return Status::ResourceExhausted(std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " +
                                         std::to_string(n[2]) + " grid points exceed the limit of " +
                                         std::to_string(limits.max_points),
                                     names[largest < 0 ? 0 : largest]);
  }
  plan.grid = core::GridSpec::Spanning(extent.lo, extent.hi, n[0], n[1], n[2]);
  if (plan.value_bytes() + kKeyframeOverheadBytes > limits.max_message_bytes) {
    return Status::ResourceExhausted("one keyframe of " + std::to_string(plan.value_bytes()) +
                                         " bytes of values exceeds the message limit of " +
                                         std::to_string(limits.max_message_bytes) +
                                         " bytes: ask for fewer fields or points, or a quantized encoding",
                                     "spec.fields");
  }
  return plan;
}

}  // namespace ts::stream
