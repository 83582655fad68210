#include "ts/render/scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ts/render/lighting.h"

namespace ts::render {

Camera DefaultCamera(const TunnelScene& scene) {
  // Full-scale distances, times the tunnel's length scale: a model's eye is at its head height.
  const float s = LengthScale(scene);
  const float eye = 1.7f * s;
  const float x = std::min(5.0f * s, 0.5f * scene.tunnel_size_m.x);
  Camera camera = Camera::LookingAt({x, 0.0f, eye}, {scene.fire_base_centre_m.x, 0.0f, eye});
  camera.set_clip(0.1f * s, std::max(1000.0f * s, 1.5f * scene.tunnel_size_m.x));
  return camera;
}

Result<std::unique_ptr<Scene>> Scene::Create(Renderer& renderer, const TunnelScene& scene) {
  std::unique_ptr<Scene> out(new Scene(renderer, scene));
  auto tunnel = TunnelMesh::Create(renderer, scene);
  if (!tunnel.ok()) return tunnel.status();
  auto fire_box = FireBox::Create(renderer, scene);
  if (!fire_box.ok()) return fire_box.status();
  auto smoke = SmokeSlices::Create(renderer, scene);
  if (!smoke.ok()) return smoke.status();
  auto section = CrossSection::Create(renderer);
  if (!section.ok()) return section.status();
  auto particle_draw = ParticleDraw::Create(renderer, scene);
  if (!particle_draw.ok()) return particle_draw.status();
  auto layer = VolumeLayer::Create(renderer);
  if (!layer.ok()) return layer.status();
  out->layer_ = std::move(*layer);
  auto sensors = SensorMarks::Create(renderer);
  if (!sensors.ok()) return sensors.status();
  out->sensors_ = std::move(*sensors);
  out->section_ = std::move(*section);
  out->particle_draw_ = std::move(*particle_draw);
  out->particles_ = ParticleSystem(ParticleOptionsFor(scene));
  out->lamp_intensity_.assign(LampPositions(scene).size(), 1.0f);
  out->heat_release_peak_kw_ = HeatReleasePeakKw(scene);
  out->puffing_hz_ = PuffingFrequencyHz(scene);
  out->tunnel_ = std::move(*tunnel);
  out->fire_box_ = std::move(*fire_box);
  out->smoke_ = std::move(*smoke);
  return out;
}

Status Scene::SetKeyframes(const TemperatureGrid& before, const TemperatureGrid& after) {
  TS_RETURN_IF_ERROR(smoke_->SetKeyframes(renderer_, before, after));
  before_ = before;
  after_ = after;
  resample_ = true;
  if (section_spec_ && !section_->Set(renderer_, *section_spec_, before, after).ok()) section_->Clear();
  return Status::Ok();
}

void Scene::ClearKeyframes() {
  smoke_->Clear();
  section_->Clear();
  before_.reset();
  after_.reset();
  particles_.SetEmitters({});
  particles_.Clear();
  lamp_intensity_.assign(lamp_intensity_.size(), 1.0f);
}

Status Scene::SetSensors(std::span<const glm::vec3> positions, int picked) {
  return sensors_->Set(renderer_, positions, picked, LengthScale(scene_));
}

Status Scene::SetCrossSection(const std::optional<CrossSectionSpec>& spec) {
  section_spec_ = spec;
  if (!spec) {
    section_->Clear();
    return Status::Ok();
  }
  if (!before_) {
    section_->Clear();
    return Status::InvalidArgument("cross-section of '" + spec->field + "': no keyframes are bound yet");
  }
  Status set = section_->Set(renderer_, *spec, *before_, *after_);
  if (!set.ok()) section_->Clear();
  return set;
}

const ColourBar* Scene::colour_bar() const { return section_->empty() ? nullptr : &section_->colour_bar(); }

namespace {

// Milliseconds since `start`, after waiting for the renderer when measuring.
class PassClock {
 public:
  PassClock(Renderer& renderer, bool on) : renderer_(renderer), on_(on) {
    if (on_) renderer_.Finish();
    start_ = std::chrono::steady_clock::now();
  }
  double Lap() {
    if (!on_) return 0;
    renderer_.Finish();
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - start_).count();
    start_ = now;
    return ms;
  }

 private:
  Renderer& renderer_;
  bool on_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

void Scene::Sample(float mix, float time_s, FrameContext& frame) {
  // The measured heat release, where the experiment has it, sets the fire's strength; else the fire
  // glows as hot as the gas over the fire source is, relative to the flame threshold.
  const std::optional<float> heat_release =
      heat_release_peak_kw_ ? HeatReleaseShare(scene_, *heat_release_peak_kw_, time_s) : std::nullopt;
  if (heat_release) {
    frame.fire_glow = *heat_release;
  } else {
    const float half_x = 0.5f * scene_.fire_size_m.x;
    const float hottest = smoke_->MaxTemperature(scene_.fire_base_centre_m.x - half_x,
                                                 scene_.fire_base_centre_m.x + half_x, mix);
    const float span = std::max(scene_.fire_temperature_c - scene_.ambient_c, 1.0f);
    frame.fire_glow = std::clamp((hottest - scene_.ambient_c) / span, 0.0f, 1.0f);
  }
  const float flicker = FireFlicker(time_s, puffing_hz_);
  frame.fire_light = frame.fire_glow * flicker;
  // Where the gas burns the flames glow; the flicker is shared with the fire's light, so that
  // flames and the light they cast pulse together, and with a measured heat release they are as
  // bright as its share of the peak (never below a third: the gas is over the threshold there).
  frame.flame_emission = flicker * (heat_release ? 0.33f + 0.67f * *heat_release : 1.0f);
  frame.extinction_scale = options_.analysis ? std::clamp(options_.analysis_thinning, 0.0f, 1.0f) : 1.0f;

  const double second = std::floor(time_s);
  if (!smoke_->empty() && (resample_ || second != sampled_second_)) {
    sampled_second_ = second;
    resample_ = false;
    const TemperatureGrid& shape = smoke_->shape();
    lamp_intensity_ = LampIntensities(LampPositions(scene_), shape, smoke_->Extinction(mix));
    const std::vector<float> temperature = smoke_->Temperature(mix);
    const int sign = DownstreamSign(shape, temperature, scene_.fire_base_centre_m.x, scene_.ambient_c);
    downstream_ = glm::vec3(static_cast<float>(sign), 0.0f, 0.0f);
    particles_.SetEmitters(PlaceEmitters(shape, temperature, scene_, sign));
  }
  frame.lamp_intensity = lamp_intensity_;
  if (!options_.lamps_follow_smoke) frame.lamp_intensity.clear();  // empty: every lamp at full strength
  if (!options_.fire_light) frame.fire_light = 0;
  frame.fire_downstream = downstream_;
  frame.flow_m_s = downstream_.x * scene_.ventilation_m_s;
  if (section_spec_ && !section_->empty()) {
    frame.section_normal[static_cast<int>(section_spec_->axis)] = 1.0f;
    frame.section_position_m = section_spec_->position_m;
  }
  if (particles_on_ && !smoke_->empty()) {
    const float dt = last_time_s_ ? time_s - *last_time_s_ : 1e9f;
    if (std::abs(dt) > 1.0f) {
      particles_.Clear();
      particles_.WarmUp(3.0f);
    } else {
      particles_.Step(dt);
    }
    last_time_s_ = time_s;
  }
}

Status Scene::DrawOpaque(const FrameContext& frame, float mix) {
  renderer_.Clear(TunnelMesh::BackgroundColour());
  // Fast: the tunnel last, so that the depth test spares its costly fragments behind the others.
  const bool tunnel_last = frame.quality == Quality::kFast;
  if (!tunnel_last) TS_RETURN_IF_ERROR(tunnel_->Draw(renderer_, frame));
  TS_RETURN_IF_ERROR(fire_box_->Draw(renderer_, frame));
  TS_RETURN_IF_ERROR(section_->Draw(renderer_, frame, mix));
  if (options_.markers) {
    if (markers_ == nullptr) {
      auto markers = VisibilityMarkers::Create(renderer_, scene_);
      if (!markers.ok()) return markers.status();
      markers_ = std::move(*markers);
    }
    TS_RETURN_IF_ERROR(markers_->Draw(renderer_, frame));
  }
  TS_RETURN_IF_ERROR(sensors_->Draw(renderer_, frame));
  return tunnel_last ? tunnel_->Draw(renderer_, frame) : Status::Ok();
}

Status Scene::DrawTransparent(const FrameContext& frame, float mix) {
  const bool particles = particles_on_ && !smoke_->empty();
  if (!particles) return options_.smoke ? smoke_->Draw(renderer_, frame, mix) : Status::Ok();
  TS_RETURN_IF_ERROR(particle_draw_->Prepare(renderer_, particles_.particles(), frame));
  // Smoke off: the flame particles alone.
  if (!options_.smoke) return particle_draw_->DrawFartherThan(renderer_, frame, -1.0f);
  return smoke_->Draw(renderer_, frame, mix, [&](float distance_x) {
    return particle_draw_->DrawFartherThan(renderer_, frame, distance_x);
  });
}

Status Scene::DrawOverlays(const FrameContext& frame, float mix) {
  // The analysis view: the cross-section again, over the smoke, where it is the nearest opaque
  // thing (the depth test passes on its own depth), so that no smoke in front hides it.
  if (!options_.analysis) return Status::Ok();
  return section_->Draw(renderer_, frame, mix);
}

VolumeLayer::DrawnBox Scene::DrawnBox(const FrameContext& frame) const {
  // Slices span the tunnel's cross-section; the margin each way covers the particles' quads (up to
  // 0.75 of their size from their centre) wherever a particle is, both sized to the tunnel.
  const float margin = std::max(1.5f * LengthScale(scene_), 1.2f * ParticleSizeM(scene_));
  const glm::vec3 size = scene_.tunnel_size_m;
  std::optional<std::pair<float, float>> x;
  if (options_.smoke) x = smoke_->FastDrawnRangeX(frame);
  if (particles_on_) {
    for (const Particle& p : particles_.particles()) {
      x = x ? std::pair{std::min(x->first, p.position.x), std::max(x->second, p.position.x)}
            : std::pair{p.position.x, p.position.x};
    }
  }
  if (!x) return VolumeLayer::DrawnBox{.nothing = true};
  return VolumeLayer::DrawnBox{{x->first - margin, -0.5f * size.y - margin, -margin},
                               {x->second + margin, 0.5f * size.y + margin, size.z + margin}};
}

Status Scene::Draw(const Camera& camera, float aspect, float mix, float time_s) {
  PassClock clock(renderer_, measure_passes_);
  FrameContext frame;
  frame.view_projection = camera.Projection(aspect) * camera.View();
  frame.camera_position = camera.position();
  frame.camera_forward = camera.Forward();
  frame.time_s = time_s;
  frame.quality = options_.quality;
  frame.vertex_light = options_.vertex_light;
  Sample(mix, time_s, frame);
  pass_times_ = PassTimes{};
  pass_times_.setup_ms = clock.Lap();

  TS_RETURN_IF_ERROR(DrawOpaque(frame, mix));
  pass_times_.opaque_ms = clock.Lap();
  if (!options_.smoke && !particles_on_) return Status::Ok();
  const bool fast = options_.quality == Quality::kFast && !layer_failed_ && !smoke_->empty();
  if (fast) {
    if (Status begun = layer_->Begin(renderer_, std::max(1, options_.volume_scale)); !begun.ok()) {
      // A window whose depth cannot be copied: draw as the full path does, from now on.
      layer_failed_ = true;
    } else {
      frame.transparent_blend = Blend::kLayer;
      TS_RETURN_IF_ERROR(DrawTransparent(frame, mix));
      pass_times_.transparent_ms = clock.Lap();
      TS_RETURN_IF_ERROR(layer_->End(renderer_, frame.view_projection, DrawnBox(frame)));
      pass_times_.composite_ms = clock.Lap();
      return DrawOverlays(frame, mix);
    }
  }
  TS_RETURN_IF_ERROR(DrawTransparent(frame, mix));
  pass_times_.transparent_ms = clock.Lap();
  return DrawOverlays(frame, mix);
}

}  // namespace ts::render
