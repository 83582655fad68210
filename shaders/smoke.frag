#version 330 core
// Colour and opacity of a smoke slice (seed sections 5.3.2, 5.3.7, 5.3.8, Algorithm 1).
// Opacity: Beer–Lambert over the slab the slice stands for, along the ray: alpha =
// 1 - exp(-K * spacing * depth scale * analysis factor / |cos|), |cos| the ray's angle to the
// tunnel's axis (a ray crossing the slices obliquely goes farther through each slab; clamped so
// that slices seen edge-on do not turn into lines). Colour: grey by the optical density per metre,
// D = K / ln 10 (section 5.3.8: dense smoke black, thin smoke grey), lit by the ceiling lamps
// above the slice as the smoke dims them, and warmed by the fire only within a few metres of it.
// Above the fire threshold the smoke thins to nothing (Algorithm 1: no smoke where it burns); the
// flames are flame.frag's own pass. A marbled texture, drifting with the flow, varies the optical
// depth around its mean (section 5.3.2), and slices fade out where they meet the walls, road,
// ceiling and the fire box (section 5.3.6).

uniform float u_fire_temperature_c;
uniform float u_slice_spacing;  // m: the slab each slice stands for
uniform float u_depth_scale;    // 1, or the moving slice's share of its slab (section 5.3.5)
uniform float u_extinction_scale;  // 1 (realistic), or the analysis view's thinning
uniform vec3 u_tunnel_size;     // length (x), width (y), height (z), m
uniform float u_time_s;
uniform vec3 u_camera_position;
#ifndef TS_NO_BOX
uniform vec3 u_fire_box_lo;     // the fire box, m: the smoke fades into it
uniform vec3 u_fire_box_hi;
#endif
uniform vec3 u_flow;            // m/s along x the marble drifts with (0: none)
uniform vec3 u_section_normal;  // the cross-section: dot(p, normal) = position; normal 0: none
uniform float u_section_position;

in float v_temperature;
in float v_extinction;
in vec3 v_position;
in float v_lamp_light;  // the lamps' light at this vertex (smoke.vert)
in float v_fire_light;  // the fire's

out vec4 o_colour;

#include "noise.glsl"

void main() {
  vec3 p = v_position;
  float half_width = 0.5 * u_tunnel_size.y;
  // Soft edges: fade over a fraction of the cross-section, at least a few centimetres (model scale).
  float wall_fade = max(0.08 * u_tunnel_size.y, 0.02);
  float floor_fade = max(0.06 * u_tunnel_size.z, 0.02);
  vec3 ray = p - u_camera_position;
  vec3 dir = ray * inversesqrt(max(dot(ray, ray), 1e-8));
  float along = max(abs(dir.x), 0.3);
  float slab_along_ray = u_slice_spacing * u_depth_scale / along;
  float depth = v_extinction * slab_along_ray * u_extinction_scale;
#ifndef TS_NO_FLAME
  // Algorithm 1: where it burns there is no smoke; over a band so that no line is drawn.
  depth *= 1.0 - smoothstep(u_fire_temperature_c - 60.0, u_fire_temperature_c + 40.0, v_temperature);
#endif
  // Clear air, the most of most slices: leave before any other work. 1 - exp(-1.25 d) < 0.004
  // (1.25 the marble's peak; the soft edge below only lowers d).
  if (depth < 0.0032) discard;

  // Soft edges (section 5.3.6) by the distance along the ray from the slice to the surface behind
  // it (the walls, road, ceiling, the fire box, the cross-section: boxes and a plane, so that the
  // distance is exact): a
  // slice stands for the slab behind it, so a surface inside that slab gets only the share of the
  // slab's optical depth in front of it. The picture's optical depth then grows continuously along
  // a wall instead of in one step per slice (the stepped bands), and a slice fades out exactly where
  // it cuts a surface. (A fade by the distance to the wall left a clear strip at every slice's rim,
  // seen along the tunnel as a nest of frames.)
  vec3 inv = 1.0 / max(abs(dir), vec3(1e-5));
  float to_wall = ((dir.y > 0.0 ? half_width - p.y : half_width + p.y)) * inv.y;
  float to_road = (dir.z > 0.0 ? u_tunnel_size.z - p.z : p.z) * inv.z;
  float behind = min(to_wall, to_road);
  // The cross-section is a plane too.
  float toward_section = dot(dir, u_section_normal);
  if (abs(toward_section) > 1e-5) {
    float t = (u_section_position - dot(p, u_section_normal)) / toward_section;
    if (t > 0.0) behind = min(behind, t);
  }
  // TS_NO_BOX (SmokeSlices, for slices more than a slab from the fire box along x): no ray from
  // such a slice meets the box within the slab, so the test is left out.
#ifndef TS_NO_BOX
  vec3 sgn = sign(dir) + vec3(equal(dir, vec3(0.0)));
  vec3 t_near = (mix(u_fire_box_hi, u_fire_box_lo, 0.5 + 0.5 * sgn) - p) * sgn * inv;
  vec3 t_far = (mix(u_fire_box_lo, u_fire_box_hi, 0.5 + 0.5 * sgn) - p) * sgn * inv;
  float box_in = max(max(t_near.x, t_near.y), t_near.z), box_out = min(min(t_far.x, t_far.y), t_far.z);
  if (box_in <= box_out && box_out > 0.0) behind = min(behind, max(box_in, 0.0));
#endif
  depth *= clamp(behind / max(slab_along_ray, max(wall_fade, floor_fade)), 0.0, 1.0);

  // The marble: two octaves, each slice its own, drifting downstream with the flow.
  vec2 uv = vec2(p.y, p.z) * (1.6 / max(u_tunnel_size.z, 0.05)) + vec2(0.61 * p.x - 0.05 * u_flow.x * u_time_s, 0.0);
  float n = 0.6 * Noise(uv) + 0.4 * Noise(uv * 2.7 + vec2(3.0, 0.02 * u_time_s));
  float marble = 0.75 + 0.5 * n;  // mean about 1, so that on average the slab passes exp(-K d)
  float alpha = 1.0 - exp(-depth * marble);
  if (alpha < 0.004) discard;

  float od = v_extinction / 2.302585;  // optical density per metre, base 10
  float grey = 0.03 + 0.6 * exp(-1.8 * od);
  // Billows: the marble also shades the smoke, and the fire's light catches some more than others
  // (dense smoke takes little of it: it is lit only at its surface).
  vec3 lamps = vec3(grey) * (0.12 + vec3(1.0, 0.97, 0.92) * v_lamp_light) * (0.7 + 0.6 * n);
  vec3 fire = vec3(1.0, 0.42, 0.1) * 1.4 * v_fire_light * (0.2 + 0.8 * grey) * (0.3 + 1.4 * n * n);
  vec3 colour = lamps + fire;
  o_colour = vec4(min(colour, vec3(1.0)), alpha);
}
