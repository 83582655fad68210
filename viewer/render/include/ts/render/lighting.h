// The tunnel's lights as pure functions (seed sections 5.3.1 and 5.3.7): ceiling lamps whose light
// follows the smoke below each, and the fire's warm light, flickering and aimed downstream.
// Pure functions, thread-safe.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "ts/render/temperature_grid.h"
#include "ts/render/tunnel_scene.h"

namespace ts::render {

// Each lamp's intensity in [0, 1]: the share of its light that reaches the road through the smoke
// in the column below it, exp(-∫K dz), with K (1/m, one value per point of `grid`, e.g.
// SmokeSlices::Extinction) taken at the grid's slice nearest the lamp, across the middle of the
// tunnel. 1 for every lamp when `extinction` does not match the grid.
std::vector<float> LampIntensities(std::span<const glm::vec3> lamps, const TemperatureGrid& grid,
                                   std::span<const float> extinction);

// The fire light's flicker at `time_s`: a sum of incommensurate sines around `frequency_hz` (the
// fire's puffing, PuffingFrequencyHz), in [0.7, 1], never the same twice within a few periods.
float FireFlicker(float time_s, float frequency_hz);

// The puffing frequency of a pool fire the size of the fire box (Hz): f = 1.5 / sqrt(D), D (m) the
// diameter of a circle of the box's floor area (Cetegen & Ahmed 1993). A model fire puffs faster,
// as Froude scaling of its time says. 1.5 Hz for a box of no area.
float PuffingFrequencyHz(const TunnelScene& scene);

// A measured heat release (kW) at `time_s`: linear between the known samples on either side
// (missing ones, NaN, skipped), held at the ends; nullopt when no sample is known or the two
// spans differ in length.
std::optional<double> HeatReleaseAt(std::span<const double> times_s, std::span<const float> kw, double time_s);

// The largest known value of the scene's heat-release curve (kW); nullopt without one, or when
// it is 0 kW or less.
std::optional<float> HeatReleasePeakKw(const TunnelScene& scene);

// The fire's strength at `time_s`, 0..1: HeatReleaseAt of the scene's curve over `peak_kw`
// (HeatReleasePeakKw, computed once per scene); nullopt without a known value.
std::optional<float> HeatReleaseShare(const TunnelScene& scene, float peak_kw, double time_s);

// Which way the smoke goes from the fire at x = `fire_x`: +1 when the gas downstream in +x is
// hotter than upstream (mean excess over ambient within `reach_m`), -1 for the reverse, 0 when the
// two sides are within 10 % of each other or both near ambient (no ventilation: the plume rises).
int DownstreamSign(const TemperatureGrid& grid, std::span<const float> temperature_c, float fire_x, float ambient_c,
                   float reach_m = 60.0f);

}  // namespace ts::render
