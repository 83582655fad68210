#include "ts/render/cross_section.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "ts/render/smoke_slices.h"

namespace ts::render {
namespace {

constexpr std::array kSectionLayout = {VertexAttribute{"a_position", 3}, VertexAttribute{"a_value0", 1},
                                       VertexAttribute{"a_value1", 1}, VertexAttribute{"a_error0", 1},
                                       VertexAttribute{"a_error1", 1}, VertexAttribute{"a_nearest", 1}};

int Count(const TemperatureGrid& g, int axis) { return axis == 0 ? g.nx : (axis == 1 ? g.ny : g.nz); }

}  // namespace

Result<PlaneSamples> SamplePlane(const TemperatureGrid& grid, std::span<const float> values, SectionAxis axis,
                                 float position_m) {
  if (values.size() != grid.size() || grid.size() == 0) {
    return Status::InvalidArgument("cross-section: " + std::to_string(values.size()) + " values for " +
                                   std::to_string(grid.size()) + " grid points");
  }
  const int a = static_cast<int>(axis);
  const int u = a == 0 ? 1 : 0, v = a == 2 ? 1 : 2;  // the plane's two directions, in x, y, z order
  PlaneSamples out;
  out.rows = Count(grid, u);
  out.cols = Count(grid, v);
  if (out.rows < 2 || out.cols < 2) {
    return Status::InvalidArgument("cross-section: the plane has " + std::to_string(out.rows) + " x " +
                                   std::to_string(out.cols) + " points, at least 2 x 2 are needed");
  }
  // Where the plane lies between layers l and l + 1 of the grid along its normal.
  const int n = Count(grid, a);
  const float spacing = grid.spacing_m[a];
  const float f = spacing > 0 ? std::clamp((position_m - grid.origin_m[a]) / spacing, 0.0f, n - 1.0f) : 0.0f;
  const int l = std::min(static_cast<int>(std::floor(f)), std::max(n - 2, 0));
  const float w = n > 1 ? f - static_cast<float>(l) : 0.0f;
  const int l1 = std::min(l + 1, n - 1);
  for (int r = 0; r < out.rows; ++r) {
    for (int c = 0; c < out.cols; ++c) {
      std::array<int, 3> at0{}, at1{};
      at0[u] = at1[u] = r;
      at0[v] = at1[v] = c;
      at0[a] = l;
      at1[a] = l1;
      const float v0 = values[grid.Index(at0[0], at0[1], at0[2])];
      const float v1 = values[grid.Index(at1[0], at1[1], at1[2])];
      glm::vec3 p = grid.Point(at0[0], at0[1], at0[2]);
      p[a] = grid.origin_m[a] + f * spacing;
      out.positions.push_back(p);
      out.values.push_back(w == 0.0f ? v0 : v0 + w * (v1 - v0));
    }
  }
  return out;
}

float NearestSensorStepM(const TemperatureGrid& grid) {
  return std::max({grid.spacing_m.x, grid.spacing_m.y, grid.spacing_m.z, 1e-3f});
}

Result<std::unique_ptr<CrossSection>> CrossSection::Create(Renderer& renderer) {
  auto program = renderer.CreateBuiltinProgram(BuiltinShader::kCrossSection);
  if (!program.ok()) return program.status();
  std::unique_ptr<CrossSection> section(new CrossSection());
  section->program_ = std::move(*program);
  return section;
}

Status CrossSection::Set(Renderer& renderer, const CrossSectionSpec& spec, const TemperatureGrid& before,
                         const TemperatureGrid& after) {
  if (!before.SameShape(after)) return Status::InvalidArgument("cross-section: the two keyframes lie on different grids");
  const std::vector<float>* v0 = before.Field(spec.field);
  const std::vector<float>* v1 = after.Field(spec.field);
  if (v0 == nullptr || v1 == nullptr) {
    return Status::InvalidArgument("cross-section: the keyframes have no field '" + spec.field + "' of the grid's size");
  }
  auto s0 = SamplePlane(before, *v0, spec.axis, spec.position_m);
  if (!s0.ok()) return s0.status();
  auto s1 = SamplePlane(after, *v1, spec.axis, spec.position_m);
  if (!s1.ok()) return s1.status();
  std::vector<float> e0(s0->values.size(), 0.0f), e1(s0->values.size(), 0.0f);
  if (spec.hatching) {
    const Hatching& h = *spec.hatching;
    if (!(h.threshold > 0) || !std::isfinite(h.threshold)) {
      return Status::InvalidArgument("cross-section: the hatching threshold must be positive, not " +
                                     std::to_string(h.threshold));
    }
    const std::vector<float>* err0 = before.Field(h.error_field);
    const std::vector<float>* err1 = after.Field(h.error_field);
    if (err0 == nullptr || err1 == nullptr) {
      return Status::InvalidArgument("cross-section: the keyframes have no field '" + h.error_field +
                                     "' of the grid's size");
    }
    auto q0 = SamplePlane(before, *err0, spec.axis, spec.position_m);
    if (!q0.ok()) return q0.status();
    auto q1 = SamplePlane(after, *err1, spec.axis, spec.position_m);
    if (!q1.ok()) return q1.status();
    e0 = std::move(q0->values);
    e1 = std::move(q1->values);
  }
  // The distance to the nearest live sensor, from the later keyframe (it changes only when a
  // sensor drops out); -1 (no lines) without the field.
  std::vector<float> nearest(s0->values.size(), -1.0f);
  nearest_step_m_ = 0.0f;
  if (const std::vector<float>* d = after.Field(kNearestSensorField)) {
    auto q = SamplePlane(after, *d, spec.axis, spec.position_m);
    if (!q.ok()) return q.status();
    for (std::size_t i = 0; i < nearest.size(); ++i) nearest[i] = std::isfinite(q->values[i]) ? q->values[i] : -1.0f;
    nearest_step_m_ = NearestSensorStepM(after);
  }
  auto mesh = renderer.CreateMesh(kSectionLayout, s0->positions.size());
  if (!mesh.ok()) return mesh.status();
  std::vector<float> positions;
  for (const glm::vec3& p : s0->positions) positions.insert(positions.end(), {p.x, p.y, p.z});
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_position", positions));
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_value0", s0->values));
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_value1", s1->values));
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_error0", e0));
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_error1", e1));
  TS_RETURN_IF_ERROR((*mesh)->SetAttribute("a_nearest", nearest));
  TS_RETURN_IF_ERROR((*mesh)->SetTriangles(SliceTriangles(s0->rows, s0->cols)));
  mesh_ = std::move(*mesh);
  spec_ = spec;
  bar_ = MakeColourBar(spec.field, spec.scale);
  return Status::Ok();
}

Status CrossSection::Draw(Renderer& renderer, const FrameContext& frame, float mix) {
  if (mesh_ == nullptr) return Status::Ok();
  ShaderProgram& p = *program_;
  p.SetUniform("u_view_projection", frame.view_projection);
  p.SetUniform("u_mix", std::clamp(mix, 0.0f, 1.0f));
  p.SetUniform("u_scale", static_cast<int>(spec_.scale.scale));
  p.SetUniform("u_lo", spec_.scale.lo);
  p.SetUniform("u_hi", spec_.scale.hi);
  p.SetUniform("u_threshold", spec_.hatching ? spec_.hatching->threshold : 0.0f);
  p.SetUniform("u_nearest_step", nearest_step_m_);
  return renderer.Draw(p, *mesh_, DrawState{});
}

}  // namespace ts::render
