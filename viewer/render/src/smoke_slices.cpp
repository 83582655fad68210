#include "ts/render/smoke_slices.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "ts/render/smoke_optics.h"

namespace ts::render {
namespace {

constexpr std::array kSliceLayout = {VertexAttribute{"a_position", 3}, VertexAttribute{"a_temp0", 1},
                                VertexAttribute{"a_temp1", 1}, VertexAttribute{"a_ext0", 1},
                                VertexAttribute{"a_ext1", 1}};
// The flame pass's meshes: the slice's burning triangles, what flame.vert reads.
constexpr std::array kFlameLayout = {VertexAttribute{"a_position", 3}, VertexAttribute{"a_temp0", 1},
                                     VertexAttribute{"a_temp1", 1}};
// How far in front of the eye the moving slice sits: past the near plane (0.1 m), both times
// LengthScale in a model tunnel.
constexpr float kMovingSliceAhead = 0.3f;

std::vector<float> KnownOrAmbient(const std::vector<float>& values, float ambient_c) {
  std::vector<float> out(values);
  for (float& v : out) {
    if (!std::isfinite(v)) v = ambient_c;
  }
  return out;
}

Status CheckGrid(const TemperatureGrid& grid, const char* which) {
  if (grid.nx < 1 || grid.ny < 2 || grid.nz < 2) {
    return Status::InvalidArgument(std::string(which) + " keyframe: a slice needs at least 2 x 2 points, got " +
                                   std::to_string(grid.ny) + " x " + std::to_string(grid.nz));
  }
  if (grid.values_c.size() != grid.size()) {
    return Status::InvalidArgument(std::string(which) + " keyframe: " + std::to_string(grid.values_c.size()) +
                                   " values for " + std::to_string(grid.size()) + " grid points");
  }
  return Status::Ok();
}

}  // namespace

float FireReachM(const TunnelScene& scene) {
  return std::max(0.5f * scene.fire_size_m.x, 0.6f * scene.tunnel_size_m.z);
}

float FlameScaleM(const TunnelScene& scene) {
  return std::clamp(0.5f * std::min(scene.fire_size_m.y, scene.tunnel_size_m.z), 0.02f, 3.0f);
}

std::vector<int> BackToFront(std::span<const float> slice_x, float eye_x) {
  std::vector<int> order(slice_x.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(slice_x[a] - eye_x) > std::abs(slice_x[b] - eye_x);
  });
  return order;
}

std::vector<std::uint32_t> SliceTriangles(int ny, int nz) {
  std::vector<std::uint32_t> indices;
  if (ny < 2 || nz < 2) return indices;
  indices.reserve(static_cast<std::size_t>(ny - 1) * (nz - 1) * 6);
  auto at = [nz](int j, int k) { return static_cast<std::uint32_t>(j * nz + k); };
  for (int j = 0; j + 1 < ny; ++j) {
    for (int k = 0; k + 1 < nz; ++k) {
      indices.insert(indices.end(), {at(j, k), at(j + 1, k), at(j + 1, k + 1)});
      indices.insert(indices.end(), {at(j, k), at(j + 1, k + 1), at(j, k + 1)});
    }
  }
  return indices;
}

float BurningTemperatureC(const TunnelScene& scene, const glm::vec3& p, float t_c) {
  constexpr float kFuelRiseFactor = 2.5f;
  const glm::vec2 half = 0.5f * glm::vec2(scene.fire_size_m);
  const glm::vec2 centre(scene.fire_base_centre_m);
  const float margin = std::max(0.25f * 2.0f * std::min(half.x, half.y), 1e-3f);
  const glm::vec2 inside = half - glm::abs(glm::vec2(p) - centre);
  const float e = std::clamp((std::min(inside.x, inside.y) + margin) / margin, 0.0f, 1.0f);
  const float over_fuel = e * e * (3.0f - 2.0f * e);  // GLSL's smoothstep
  const float rise = t_c - scene.ambient_c;
  return rise <= 0.0f ? t_c : scene.ambient_c + rise * (1.0f + (kFuelRiseFactor - 1.0f) * over_fuel);
}

Result<std::unique_ptr<SmokeSlices>> SmokeSlices::Create(Renderer& renderer, const TunnelScene& scene) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kSmoke);
  if (!program.ok()) return program.status();
  std::unique_ptr<SmokeSlices> smoke(new SmokeSlices());
  smoke->scene_ = scene;
  smoke->program_ = std::move(*program);
  // Without the flame, temperature is not read at all.
  auto spec = BuiltinShaderSpec(BuiltinShader::kSmoke);
  if (!spec.ok()) return spec.status();
  constexpr std::string_view kInactive[] = {"a_temp0", "a_temp1", "u_fire_temperature_c", "u_ambient_c"};
  auto smoke_only = Specialise(std::move(*spec), "TS_NO_FLAME", kInactive);
  if (!smoke_only.ok()) return smoke_only.status();
  constexpr std::string_view kNoBox[] = {"u_fire_box_lo", "u_fire_box_hi"};
  auto far_from_box = Specialise(*smoke_only, "TS_NO_BOX", kNoBox);
  if (!far_from_box.ok()) return far_from_box.status();
  auto far_program = renderer.CreateProgram(*far_from_box);
  if (!far_program.ok()) return far_program.status();
  smoke->smoke_far_ = std::move(*far_program);
  auto smoke_only_program = renderer.CreateProgram(*smoke_only);
  if (!smoke_only_program.ok()) return smoke_only_program.status();
  smoke->smoke_only_ = std::move(*smoke_only_program);
  auto flame = renderer.CreateBuiltinProgram(BuiltinShader::kFlame);
  if (!flame.ok()) return flame.status();
  smoke->flame_ = std::move(*flame);
  smoke->lamps_ = LampPositions(scene);
  return smoke;
}

void SmokeSlices::Clear() {
  slices_.clear();
  slice_x_.clear();
  before_.clear();
  after_.clear();
  ext_before_.clear();
  ext_after_.clear();
  kinds_.clear();
  flame_meshes_.clear();
  shape_ = TemperatureGrid{};
}

Status SmokeSlices::SetKeyframes(Renderer& renderer, const TemperatureGrid& before,
                                 const TemperatureGrid& after) {
  TS_RETURN_IF_ERROR(CheckGrid(before, "earlier"));
  TS_RETURN_IF_ERROR(CheckGrid(after, "later"));
  if (!before.SameShape(after)) {
    return Status::InvalidArgument("the two keyframes lie on different grids");
  }
  const auto per_slice = static_cast<std::size_t>(before.ny) * before.nz;
  if (slices_.empty() || !shape_.SameShape(before)) {
    // A new grid: build one mesh per x index with its fixed positions and triangles.
    Clear();
    const std::vector<std::uint32_t> triangles = SliceTriangles(before.ny, before.nz);
    for (int i = 0; i < before.nx; ++i) {
      auto mesh = renderer.CreateMesh(kSliceLayout, per_slice);
      if (!mesh.ok()) {
        Clear();
        return mesh.status();
      }
      std::vector<float> positions;
      positions.reserve(per_slice * 3);
      for (int j = 0; j < before.ny; ++j) {
        for (int k = 0; k < before.nz; ++k) {
          glm::vec3 p = before.Point(i, j, k);
          positions.insert(positions.end(), {p.x, p.y, p.z});
        }
      }
      Status s = (*mesh)->SetAttribute("a_position", positions);
      if (s.ok()) s = (*mesh)->SetTriangles(triangles);
      if (!s.ok()) {
        Clear();
        return s;
      }
      slices_.push_back(std::move(*mesh));
      slice_x_.push_back(before.Point(i, 0, 0).x);
    }
    shape_ = before;
    shape_.values_c.clear();
  }
  before_ = KnownOrAmbient(before.values_c, scene_.ambient_c);
  after_ = KnownOrAmbient(after.values_c, scene_.ambient_c);
  spacing_m_ = before.nx > 1 ? before.spacing_m.x : scene_.tunnel_size_m.x;
  ext_before_ = PointExtinction(before, scene_, spacing_m_);
  ext_after_ = PointExtinction(after, scene_, spacing_m_);
  for (std::size_t i = 0; i < slices_.size(); ++i) {
    auto part = [&](const std::vector<float>& v) { return std::span<const float>(v.data() + i * per_slice, per_slice); };
    TS_RETURN_IF_ERROR(slices_[i]->SetAttribute("a_temp0", part(before_)));
    TS_RETURN_IF_ERROR(slices_[i]->SetAttribute("a_temp1", part(after_)));
    TS_RETURN_IF_ERROR(slices_[i]->SetAttribute("a_ext0", part(ext_before_)));
    TS_RETURN_IF_ERROR(slices_[i]->SetAttribute("a_ext1", part(ext_after_)));
  }
  Classify();
  return BuildFlameMeshes(renderer);
}

Status SmokeSlices::BuildFlameMeshes(Renderer& renderer) {
  // Only the triangles with a vertex where flame.frag can draw (within kFlameOnsetC of the
  // threshold in either keyframe): the flame pass then rasterises the burning region, not the
  // whole slice (on llvmpipe the whole slices cost 3-4 ms a frame at 1280x720).
  const float onset = scene_.fire_temperature_c - kFlameOnsetC;
  const auto per_slice = static_cast<std::size_t>(shape_.ny) * shape_.nz;
  const std::vector<std::uint32_t> all = SliceTriangles(shape_.ny, shape_.nz);
  flame_meshes_.clear();
  flame_meshes_.resize(slices_.size());
  for (std::size_t i = 0; i < slices_.size(); ++i) {
    if (kinds_[i] != SliceKind::kSmokeAndFlame) continue;
    const std::size_t base = i * per_slice;
    auto hot = [&](std::uint32_t v) {
      const glm::vec3 p = shape_.Point(static_cast<int>(i), static_cast<int>(v) / shape_.nz, static_cast<int>(v) % shape_.nz);
      return BurningTemperatureC(scene_, p, std::max(before_[base + v], after_[base + v])) >= onset;
    };
    std::vector<std::uint32_t> burning;
    for (std::size_t t = 0; t + 2 < all.size(); t += 3) {
      if (hot(all[t]) || hot(all[t + 1]) || hot(all[t + 2])) burning.insert(burning.end(), {all[t], all[t + 1], all[t + 2]});
    }
    if (burning.empty()) continue;
    auto mesh = renderer.CreateMesh(kFlameLayout, per_slice);
    if (!mesh.ok()) return mesh.status();
    std::vector<float> positions;
    positions.reserve(per_slice * 3);
    for (int j = 0; j < shape_.ny; ++j) {
      for (int k = 0; k < shape_.nz; ++k) {
        const glm::vec3 p = shape_.Point(static_cast<int>(i), j, k);
        positions.insert(positions.end(), {p.x, p.y, p.z});
      }
    }
    TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_position", positions));
    TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_temp0", std::span<const float>(before_.data() + base, per_slice)));
    TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_temp1", std::span<const float>(after_.data() + base, per_slice)));
    TS_RETURN_IF_ERROR((*mesh)->SetTriangles(burning));
    flame_meshes_[i] = std::move(*mesh);
  }
  return Status::Ok();
}

void SmokeSlices::Classify() {
  // The shaders' own thresholds: flame.frag draws nothing and smoke.frag does not thin the smoke
  // below fire - kFlameOnsetC, and smoke.frag discards a fragment when 1 - exp(-1.25 K spacing /
  // 0.3) < 0.004 (1.25 the marble's peak, 1 / 0.3 the longest oblique path through a slab; the
  // edge fade, the moving slice's weight and the analysis view's thinning only lower it). Mixed
  // values lie between the keyframes'.
  const float no_flame_below = scene_.fire_temperature_c - kFlameOnsetC;
  const float clear_below = -std::log(1.0f - 0.004f) * 0.3f / (1.25f * std::max(spacing_m_, 1e-6f));
  const auto per_slice = static_cast<std::size_t>(shape_.ny) * shape_.nz;
  kinds_.assign(slices_.size(), SliceKind::kClear);
  for (std::size_t i = 0; i < slices_.size(); ++i) {
    float hottest = -1e30f, densest = 0.0f;
    for (std::size_t v = i * per_slice; v < (i + 1) * per_slice; ++v) {
      const auto in_slice = static_cast<int>(v - i * per_slice);
      const glm::vec3 p = shape_.Point(static_cast<int>(i), in_slice / shape_.nz, in_slice % shape_.nz);
      hottest = std::max(hottest, BurningTemperatureC(scene_, p, std::max(before_[v], after_[v])));
      densest = std::max({densest, ext_before_[v], ext_after_[v]});
    }
    if (hottest >= no_flame_below) {
      kinds_[i] = SliceKind::kSmokeAndFlame;
    } else if (densest >= clear_below) {
      kinds_[i] = SliceKind::kSmokeOnly;
    }
  }
}

std::vector<SliceDraw> SmokeSlices::DrawOrder(const FrameContext& frame) const {
  std::vector<SliceDraw> draws;
  const auto moving = MovingSliceFor(slice_x_, frame.camera_position.x, frame.camera_forward.x,
                                     kMovingSliceAhead * LengthScale(scene_));
  for (int i : BackToFront(slice_x_, frame.camera_position.x)) {
    if (moving && i == moving->slice) continue;
    draws.push_back({i, slice_x_[i], 1.0f});
  }
  if (moving && moving->weight > 0.0f) {
    // Nearest of all along x, so it goes last.
    draws.push_back({moving->slice, moving->x_m, moving->weight});
  }
  return draws;
}

std::optional<std::pair<float, float>> SmokeSlices::FastDrawnRangeX(const FrameContext& frame) const {
  std::optional<std::pair<float, float>> range;
  for (const SliceDraw& d : DrawOrder(frame)) {
    if (kinds_[static_cast<std::size_t>(d.slice)] == SliceKind::kClear) continue;
    range = range ? std::pair{std::min(range->first, d.x_m), std::max(range->second, d.x_m)} : std::pair{d.x_m, d.x_m};
  }
  return range;
}

Status SmokeSlices::Draw(Renderer& renderer, const FrameContext& frame, float mix,
                         const std::function<Status(float distance_x)>& before_slice) {
  if (slices_.empty()) {
    return before_slice ? before_slice(-1.0f) : Status::Ok();
  }
  const bool fast = frame.quality == Quality::kFast;
  std::vector<float> intensity(frame.lamp_intensity);
  intensity.resize(lamps_.size(), 1.0f);
  const glm::vec3 half = 0.5f * scene_.fire_size_m;
  const glm::vec3 box_lo = scene_.fire_base_centre_m - glm::vec3(half.x, half.y, 0.0f);
  const glm::vec3 box_hi = scene_.fire_base_centre_m + glm::vec3(half.x, half.y, scene_.fire_size_m.z);
  for (ShaderProgram* p : {program_.get(), fast ? smoke_only_.get() : nullptr, fast ? smoke_far_.get() : nullptr}) {
    if (p == nullptr) continue;
    p->SetUniform("u_view_projection", frame.view_projection);
    p->SetUniform("u_mix", std::clamp(mix, 0.0f, 1.0f));
    p->SetUniform("u_fire_temperature_c", scene_.fire_temperature_c);
    p->SetUniform("u_slice_spacing", spacing_m_);
    p->SetUniform("u_extinction_scale", frame.extinction_scale);
    p->SetUniform("u_tunnel_size", scene_.tunnel_size_m);
    p->SetUniform("u_time_s", frame.time_s);
    p->SetUniform("u_camera_position", frame.camera_position);
    p->SetUniform("u_lamp_count", static_cast<int>(lamps_.size()));
    p->SetUniform("u_lamp_positions", lamps_);
    p->SetUniform("u_lamp_intensity", std::span<const float>(intensity));
    p->SetUniform("u_fire_position", FireLightPosition(scene_));
    p->SetUniform("u_fire_light", frame.fire_light);
    p->SetUniform("u_fire_reach", FireReachM(scene_));
    p->SetUniform("u_fire_box_lo", box_lo);
    p->SetUniform("u_fire_box_hi", box_hi);
    p->SetUniform("u_ambient_c", scene_.ambient_c);
    p->SetUniform("u_flow", glm::vec3(frame.flow_m_s, 0.0f, 0.0f));
    p->SetUniform("u_section_normal", frame.section_normal);
    p->SetUniform("u_section_position", frame.section_position_m);
  }
  ShaderProgram& flame = *flame_;
  flame.SetUniform("u_view_projection", frame.view_projection);
  flame.SetUniform("u_mix", std::clamp(mix, 0.0f, 1.0f));
  flame.SetUniform("u_fire_temperature_c", scene_.fire_temperature_c);
  flame.SetUniform("u_display_max_c", scene_.display_max_c);
  flame.SetUniform("u_slice_spacing", spacing_m_);
  flame.SetUniform("u_tunnel_size", scene_.tunnel_size_m);
  flame.SetUniform("u_time_s", frame.time_s);
  flame.SetUniform("u_flame_scale", FlameScaleM(scene_));
  flame.SetUniform("u_emission", frame.flame_emission);
  flame.SetUniform("u_fire_box_lo", box_lo);
  flame.SetUniform("u_fire_box_hi", box_hi);
  flame.SetUniform("u_ambient_c", scene_.ambient_c);
  DrawState state;
  state.depth_write = false;
  state.blend = frame.transparent_blend;
  const glm::vec3 size = scene_.tunnel_size_m;
  const float box_reach = 1.01f * std::max({spacing_m_, 0.08f * size.y, 0.06f * size.z, 0.02f});
  DrawState emissive = state;
  emissive.blend = frame.glow_blend();
  for (const SliceDraw& d : DrawOrder(frame)) {
    if (before_slice) TS_RETURN_IF_ERROR(before_slice(std::abs(d.x_m - frame.camera_position.x)));
    const SliceKind k = fast ? kinds_[static_cast<std::size_t>(d.slice)] : SliceKind::kSmokeAndFlame;
    if (k == SliceKind::kClear) continue;
    // smoke.frag fades a slice over max(slab along the ray, the fade floor) behind it; along x that
    // reaches at most max(spacing, floor): a box farther than that along x is never in the fade.
    const bool near_box = d.x_m > box_lo.x - box_reach && d.x_m < box_hi.x + box_reach;
    ShaderProgram& p = k == SliceKind::kSmokeOnly ? (near_box ? *smoke_only_ : *smoke_far_) : *program_;
    p.SetUniform("u_offset_x", d.x_m - slice_x_[d.slice]);
    p.SetUniform("u_depth_scale", d.depth_scale);
    TS_RETURN_IF_ERROR(renderer.Draw(p, *slices_[d.slice], state));
    const Mesh* flame_mesh = flame_meshes_[static_cast<std::size_t>(d.slice)].get();
    if (k != SliceKind::kSmokeAndFlame || flame_mesh == nullptr || frame.flame_emission <= 0.0f) continue;
    // The flame's light on top of this slice's smoke: the slices nearer the eye then dim it.
    flame.SetUniform("u_offset_x", d.x_m - slice_x_[d.slice]);
    flame.SetUniform("u_depth_scale", d.depth_scale);
    TS_RETURN_IF_ERROR(renderer.Draw(flame, *flame_meshes_[static_cast<std::size_t>(d.slice)], emissive));
  }
  return before_slice ? before_slice(-1.0f) : Status::Ok();
}

std::vector<float> SmokeSlices::Mixed(const std::vector<float>& a, const std::vector<float>& b, float mix) {
  const float m = std::clamp(mix, 0.0f, 1.0f);
  std::vector<float> out(a.size());
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) out[i] = a[i] + m * (b[i] - a[i]);
  return out;
}

float SmokeSlices::MaxTemperature(float x_lo, float x_hi, float mix) const {
  if (slices_.empty()) return scene_.ambient_c;
  const auto per_slice = static_cast<std::size_t>(shape_.ny) * shape_.nz;
  const float m = std::clamp(mix, 0.0f, 1.0f);
  auto slice_max = [&](std::size_t i) {
    float best = -1e30f;
    for (std::size_t v = i * per_slice; v < (i + 1) * per_slice; ++v) {
      best = std::max(best, before_[v] + m * (after_[v] - before_[v]));
    }
    return best;
  };
  float best = -1e30f;
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < slice_x_.size(); ++i) {
    if (slice_x_[i] >= x_lo && slice_x_[i] <= x_hi) best = std::max(best, slice_max(i));
    const float centre = 0.5f * (x_lo + x_hi);
    if (std::abs(slice_x_[i] - centre) < std::abs(slice_x_[nearest] - centre)) nearest = i;
  }
  return best > -1e30f ? best : slice_max(nearest);
}

}  // namespace ts::render
