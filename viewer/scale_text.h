// The HUD's lengths and times in the experiment's own units (model metres and seconds for a
// model-scale test) with enough decimals for the tunnel's size, and, for a model at 1:N, their
// full-scale equivalents beside them under Froude scaling (lengths x N, times x sqrt(N); physics.md
// "Scale"). Every number comes from the server's metadata. Pure, thread-safe.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "ts/client/client.h"

namespace ts::viewer {

// True for a model-scale experiment at 1:N with N > 1.
bool IsModelScale(const client::ExperimentMetadata& m);

// Decimals for a length in this tunnel: 1 in a tunnel at least 3 m high, 2 down to 0.3 m, else 3.
int LengthDecimals(const client::ExperimentMetadata& m);

// "model scale 1:20 (Froude): full scale = lengths x 20, times x 4.47"; "" at full scale.
std::string ScaleLine(const client::ExperimentMetadata& m);

// "time 60.0 s (0 .. 120 s)", for a model "time 60.0 s (0 .. 120 s); full scale 268.3 s".
std::string TimeLine(const client::ExperimentMetadata& m, double time_s);
// "580.0 s since ignition (at 20.0 s)": the time on the clock two experiments are lined up on
// (--since-ignition, --compare); before the ignition the seconds are negative.
std::string IgnitionLine(const client::ExperimentMetadata& m, double time_s);
// "heat release 95.3 MW (measured)" at `time_s` from the experiment's hrr_kw curve (with the
// full-scale equivalent, x N^(5/2), for a model); "" when it has none.
std::string HeatReleaseLine(const client::ExperimentMetadata& m, double time_s);

// "camera x 1.25  y 0.00  z 0.09 m", for a model "...; full scale x 25.0  y 0.0  z 1.7 m".
std::string CameraLine(const client::ExperimentMetadata& m, const glm::vec3& camera_m);

// "10.00 x 0.40 x 0.30 m", for a model with "(full scale 200.0 x 8.0 x 6.0 m)" after it.
std::string TunnelLine(const client::ExperimentMetadata& m);

}  // namespace ts::viewer
