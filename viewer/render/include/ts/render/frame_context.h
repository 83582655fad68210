// The per-frame values every scene piece draws with. Plain value.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "ts/render/render_options.h"
#include "ts/render/renderer.h"

namespace ts::render {

struct FrameContext {
  glm::mat4 view_projection{1.0f};
  glm::vec3 camera_position{0.0f};
  glm::vec3 camera_forward{1.0f, 0.0f, 0.0f};
  float time_s = 0.0f;     // playback time: animates flames and smoke texture
  float fire_glow = 0.0f;  // 0 (cold) .. 1 (burning): lights the tunnel and the fire box
  float fire_light = 0.0f;  // fire_glow times its flicker: the fire's light on the tunnel
  float flame_emission = 0.0f;  // 0 .. 1: the flames' brightness, flickering (flame.frag, particles)
  glm::vec3 fire_downstream{0.0f};       // unit x direction the smoke goes, or 0 without flow
  std::vector<float> lamp_intensity;     // per ceiling lamp, 0 .. 1 (LampIntensities); empty: all 1
  // The smoke's extinction is drawn times this: 1 in the realistic view, the analysis view's
  // thinning factor in the analysis view (render_options.h).
  float extinction_scale = 1.0f;
  // The flow along the tunnel at the fire, m/s (+x positive): the ventilation's speed, its sign
  // from where the hot gas goes (DownstreamSign). Drifts the smoke's texture.
  float flow_m_s = 0.0f;
  // The shown cross-section's plane, dot(p, section_normal) = section_position_m (the normal a unit
  // axis), for the smoke's soft edge against it; normal 0 when none is shown.
  glm::vec3 section_normal{0.0f};
  float section_position_m = 0.0f;
  // How smoke, flames and particles blend: kOver onto the picture, kLayer into the volume layer.
  Blend transparent_blend = Blend::kOver;
  // How flames and flame particles blend: kGlow onto the picture, kGlowLayer into the layer.
  Blend glow_blend() const { return transparent_blend == Blend::kLayer ? Blend::kGlowLayer : Blend::kGlow; }
  // kFast lets pieces use their cheaper programs that draw the same pixels (TunnelMesh: one
  // program per surface); kFull draws exactly as before the fast path existed.
  Quality quality = Quality::kFull;
  // With kFast: the tunnel's light computed per vertex of a graded mesh (TunnelMesh), not per pixel.
  bool vertex_light = false;
};

}  // namespace ts::render
