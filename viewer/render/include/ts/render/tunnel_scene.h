// What the renderer needs to know about an experiment to draw it: the tunnel box, the fire source
// box, and the temperatures that set the look of smoke and flame. The viewer fills it from the
// server's metadata; the renderer never sees the wire types. Plain value.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace ts::render {

struct TunnelScene {
  glm::vec3 tunnel_size_m{100.0f, 10.0f, 6.0f};  // length (x), width (y), height (z)
  glm::vec3 fire_base_centre_m{50.0f, 0.0f, 0.0f};
  glm::vec3 fire_size_m{2.0f, 2.0f, 0.5f};
  float ambient_c = 20.0f;             // no smoke at or below
  float fire_temperature_c = 400.0f;   // flame above
  float display_min_c = 0.0f;          // the experiment's display range for temperature
  float display_max_c = 1000.0f;
  float smoke_opacity_scale = 4.0f;    // opacity per unit of (T - ambient) / display span
  float ventilation_m_s = 0.0f;        // the ventilation's speed (m/s, >= 0; 0 unknown or none)
  // The measured heat release over time (s, kW; NaN missing), where the experiment has one: the
  // fire's light and flames follow it (lighting.h FireStrength). Empty: they follow the gas
  // temperature over the fire instead.
  std::vector<double> hrr_times_s;
  std::vector<float> hrr_kw;
};

// Metres of this tunnel per metre of a full-scale road tunnel: 1 for a tunnel at least 5 m high,
// else its height / 5 m (a 0.3 m model tunnel: 0.06, about its 1:20). The renderer's sizes meant
// for a full-scale tunnel (eye height, near plane, lamp spacing, sensor marks) are multiplied by
// it, so that a model tunnel is drawn as its full-scale twin would be, in its own metres.
float LengthScale(const TunnelScene& scene);

// The largest number of ceiling lamps the tunnel shader takes.
inline constexpr int kMaxLamps = 32;

// Where the fire's light comes from: the flames above the fire box, not its base.
glm::vec3 FireLightPosition(const TunnelScene& scene);

// Ceiling lamps at even spacing along the tunnel's centreline, just below the ceiling: about one
// every 30 m of full scale (30 m x LengthScale), at least 4 and at most kMaxLamps.
std::vector<glm::vec3> LampPositions(const TunnelScene& scene);

}  // namespace ts::render
