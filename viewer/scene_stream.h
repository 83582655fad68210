// The viewer's scene on the server (proto/README.md, "Scenes" and "Playback"): one SceneClient
// connection with one scene of the fields the viewer renders, played by the server's clock. The
// render thread asks for the keyframe pair around the playback time (PairAt) and sends the
// timeline's commands (Control); keyframes arrive on the client's reader thread and are kept by
// index, those far from the playback time dropped.
//
// Thread-safety: every method may be called from any thread.
// Failure: Open and Control return the server's Status; a keyframe that cannot be converted is
// dropped and kept as last_error().
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "convert.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/status.h"

namespace ts::viewer {

// The two keyframes around a time and where the time lies between them (playback.h's Bracket).
struct KeyframePairView {
  std::shared_ptr<const ViewerKeyframe> before, after;
  float mix = 0;
};

class SceneStream {
 public:
  // Connects to host:port and opens the viewer's scene (ViewerSceneSpec) paused at `time_s`.
  static Result<std::unique_ptr<SceneStream>> Open(const std::string& host, std::uint16_t port,
                                                   const client::TlsOptions& tls,
                                                   const client::ExperimentMetadata& metadata,
                                                   client::Encoding encoding, double time_s);
  ~SceneStream();
  SceneStream(const SceneStream&) = delete;
  SceneStream& operator=(const SceneStream&) = delete;

  // Sends one playback action; the reply's state becomes the clock.
  Status Control(const client::PlaybackCommand& command);
  // The experiment time the clock shows now (by the estimated server clock).
  double TimeNow() const;
  client::PlaybackState playback() const;
  const std::vector<double>& keyframe_times_s() const { return info_.keyframe_times_s; }
  const client::Grid& grid() const { return info_.grid; }

  // The pair around `t_s` when both have arrived. Drops keyframes far from that pair.
  std::optional<KeyframePairView> PairAt(double t_s);
  // Waits until the pair around `t_s` has arrived (seeking the server there first when it is not
  // held). kUnavailable on timeout or a broken connection.
  Status SeekAndWait(double t_s, std::chrono::milliseconds timeout);

  // Asks the server for `field` as well as what the viewer renders, for a cross-section ("": no
  // extra field), with UpdateScene: only what is shown is computed and sent. Keyframes of the
  // older spec are dropped as they arrive; the pair drawn meanwhile stays (SceneDrawer holds it).
  Status ShowField(const std::string& field);

  std::size_t held_keyframes() const;
  std::string last_error() const;

 private:
  SceneStream() = default;
  void OnKeyframe(client::Keyframe keyframe);
  bool HasPairLocked(double t_s) const;

  std::unique_ptr<client::SceneClient> client_;
  client::SceneInfo info_;
  client::SceneSpec base_spec_;  // what the viewer renders, without a cross-section's field

  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  client::PlaybackState state_;  // the newest by version
  std::map<std::uint32_t, std::shared_ptr<const ViewerKeyframe>> keyframes_;  // by index
  std::uint64_t spec_version_ = 0;  // keyframes of an older spec are dropped
  std::string last_error_;
};

}  // namespace ts::viewer
