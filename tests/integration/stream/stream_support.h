// Helpers for the streaming integration tests: scene specs on the sample experiment
// (memorial-615b: 853.4 x 8.8 x 7.9 m, 86 keyframes from 0 to 2507 s), a connected SceneClient,
// waiting for keyframes of one scene, raw scene and seek messages, and the resident memory of a
// process.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ts/client/scene_client.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::testing {

inline constexpr const char* kSample = "memorial-615b";
inline constexpr double kSampleLength = 853.4, kSampleWidth = 8.8, kSampleHeight = 7.9;

// The whole tunnel on an nx x ny x nz grid.
client::SceneSpec Volume(std::vector<std::string> fields, int nx, int ny, int nz,
                         client::Encoding encoding = client::Encoding::kFloat32);
// A cross-section x = `x_m` with ny x nz points.
client::SceneSpec Section(std::vector<std::string> fields, double x_m, int ny, int nz,
                          client::Encoding encoding = client::Encoding::kFloat32);

// A SceneClient on 127.0.0.1:port, or nullptr with the reason in `error`.
std::unique_ptr<client::SceneClient> ConnectScenes(std::uint16_t port, std::string* error,
                                                   client::SceneClientOptions options = {});

// Keyframes of `scene` (others are dropped) until `enough` holds for those collected, or `timeout`.
std::vector<client::Keyframe> KeyframesUntil(client::SceneClient& c, std::uint32_t scene,
                                             const std::function<bool(const std::vector<client::Keyframe>&)>& enough,
                                             std::chrono::milliseconds timeout);
// The first keyframe of `scene` with `index` (and spec_version, when given), within `timeout`.
std::optional<client::Keyframe> WaitForKeyframe(client::SceneClient& c, std::uint32_t scene, std::uint32_t index,
                                                std::chrono::milliseconds timeout,
                                                std::optional<std::uint64_t> spec_version = std::nullopt);

// Wire messages for raw connections (RawConnection), to send what SceneClient would not: an
// OpenSceneRequest of `spec` starting at `time_s`, a whole-tunnel temperature spec of the sample,
// and a PlaybackRequest seeking `scene` to `t`.
::tunnelsight::v1::Envelope OpenRequest(std::uint64_t id, const ::tunnelsight::v1::SceneSpec& spec, double time_s);
::tunnelsight::v1::SceneSpec WireVolume(int nx, int ny, int nz);
::tunnelsight::v1::Envelope SeekRequest(std::uint64_t id, std::uint32_t scene, double t);

// VmRSS of process `pid` in bytes (from /proc/<pid>/status); 0 when unreadable.
std::size_t ResidentBytes(int pid);
// The pid of this process's child running `name` (its /proc comm, at most 15 characters); 0 if none.
int ChildPid(const std::string& name);

}  // namespace ts::testing
