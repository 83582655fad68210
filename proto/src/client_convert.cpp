#include "client_convert.h"

#include <bit>
#include <cstring>

namespace ts::client {
namespace {

std::array<double, 3> FromVec(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

void ToVec(const std::array<double, 3>& a, v1::Vec3* v) {
  v->set_x(a[0]);
  v->set_y(a[1]);
  v->set_z(a[2]);
}

// Little-endian float32 bytes to floats.
std::vector<float> DecodeFloats(const std::string& bytes) {
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  if constexpr (std::endian::native == std::endian::big) {
    for (float& f : out) {
      std::uint32_t u = std::bit_cast<std::uint32_t>(f);
      u = (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
      f = std::bit_cast<float>(u);
    }
  }
  return out;
}

}  // namespace

Result<v1::GetFrameRequest> ToProto(const FrameRequest& request) {
  if (request.region_lo_m.has_value() != request.region_hi_m.has_value()) {
    return Status::InvalidArgument("a region needs both region_lo_m and region_hi_m");
  }
  v1::GetFrameRequest out;
  out.set_experiment(request.experiment);
  out.set_time_s(request.time_s);
  for (const auto& f : request.fields) out.add_fields(f);
  if (request.region_lo_m) {
    ToVec(*request.region_lo_m, out.mutable_region()->mutable_lo_m());
    ToVec(*request.region_hi_m, out.mutable_region()->mutable_hi_m());
  }
  out.set_nx(request.nx);
  out.set_ny(request.ny);
  out.set_nz(request.nz);
  return out;
}

std::vector<ExperimentEntry> FromProto(const v1::ListExperimentsReply& reply) {
  std::vector<ExperimentEntry> out;
  out.reserve(static_cast<std::size_t>(reply.experiments_size()));
  for (const auto& e : reply.experiments()) {
    out.push_back({e.name(), e.title(), e.scale(), e.sensor_count(), e.start_time_s(), e.end_time_s()});
  }
  return out;
}

ExperimentMetadata FromProto(const v1::GetMetadataReply& r) {
  ExperimentMetadata m;
  m.name = r.name();
  m.title = r.title();
  m.description = r.description();
  m.source = r.source();
  m.scale = r.scale();
  m.scale_factor = r.scale_factor();
  m.ambient_temperature_c = r.ambient_temperature_c();
  m.tunnel_size_m = {r.tunnel().length_m(), r.tunnel().width_m(), r.tunnel().height_m()};
  m.fire_base_centre_m = FromVec(r.fire().base_centre_m());
  m.fire_size_m = FromVec(r.fire().size_m());
  if (r.fire().has_peak_hrr_kw()) m.peak_hrr_kw = r.fire().peak_hrr_kw();
  m.ventilation_kind = r.ventilation().kind();
  m.ventilation_direction = r.ventilation().direction();
  if (r.ventilation().has_velocity_m_s()) m.ventilation_velocity_m_s = r.ventilation().velocity_m_s();
  m.fire_temperature_c = r.thresholds().fire_temperature_c();
  m.visibility_factor = r.thresholds().visibility_factor();
  m.max_visibility_m = r.thresholds().max_visibility_m();
  for (const auto& [name, range] : r.ranges()) m.ranges[name] = {range.min(), range.max()};
  m.start_time_s = r.start_time_s();
  m.end_time_s = r.end_time_s();
  m.keyframe_times_s.assign(r.keyframe_times_s().begin(), r.keyframe_times_s().end());
  m.sensors.reserve(static_cast<std::size_t>(r.sensors_size()));
  for (const auto& s : r.sensors()) {
    m.sensors.push_back({s.id(), s.kind(), s.quantity(), s.unit(), FromVec(s.position_m())});
  }
  return m;
}

Result<Frame> FromProto(const v1::GetFrameReply& r) {
  if (r.nx() < 1 || r.ny() < 1 || r.nz() < 1) {
    return Status::Internal("the server sent a frame with an empty grid");
  }
  Frame f;
  f.time_s = r.time_s();
  f.origin_m = FromVec(r.origin_m());
  f.spacing_m = FromVec(r.spacing_m());
  f.nx = r.nx();
  f.ny = r.ny();
  f.nz = r.nz();
  const std::size_t cells =
      static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny) * static_cast<std::size_t>(f.nz);
  for (const auto& field : r.fields()) {
    if (field.values().size() != cells * sizeof(float)) {
      return Status::Internal("the server sent field '" + field.name() + "' with " +
                              std::to_string(field.values().size()) + " bytes for " + std::to_string(cells) + " cells");
    }
    f.fields[field.name()] = DecodeFloats(field.values());
  }
  return f;
}

}  // namespace ts::client
