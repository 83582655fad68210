// The viewer's live state (issue 19, proto/README.md "Live experiments"): on a live experiment the
// scene's keyframe times grow as data arrives (client::SceneExtension), the playhead rides the newest
// data (PlaybackState.live) or is scrubbed back, and a marker says how old the newest data is and,
// when behind, how far. Pure logic for SceneStream and the HUD: no I/O, no GL, no state.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "ts/client/scene_client.h"

namespace ts::viewer {

// What the viewer knows of a live experiment's data edge: from its metadata at first, then from
// every SceneExtension.
struct LiveEdge {
  bool recording = false;  // still live; false once the closing extension came
  double until_s = 0;      // experiment time of the newest reading row
  std::int64_t rows = 0;   // reading rows stored
  // Server clock when the newest rows were acknowledged; none before the first extension.
  std::optional<double> received_server_s;
  // Server clock when the viewer started watching (before any extension): the data is at least
  // this old while none comes.
  std::optional<double> watched_since_server_s;
};

// The edge `extension` reports.
LiveEdge EdgeOf(const client::SceneExtension& extension);

// Drops the held keyframes whose index an extension from `first_index` on gave a new meaning: a
// keyframe keeps its index, so those at first_index and beyond may now stand for another time.
template <typename Held>
void DropFromIndex(std::map<std::uint32_t, Held>& held, std::uint32_t first_index) {
  held.erase(held.lower_bound(first_index), held.end());
}

// The clock after an extension brought `pushed`: it replaces `held` when it is at least as new (the
// same version when only its end grew), else `held` stays with the later of the two ends (a live
// record only grows).
client::PlaybackState ExtendedClock(const client::PlaybackState& held, const client::PlaybackState& pushed);

// How old something is, for a person: "0.8 s", "45 s", "3 min 05 s", "2 h 03 min"; below 0 (the
// clock estimate's error) it is "0.0 s".
std::string AgeText(double age_s);

// Data older than this looks stopped: the marker turns to a warning (a logger sends every second or so).
inline constexpr double kStaleAfterS = 10;

// The marker: the status panel's line, and the short badge the HUD draws over the picture's middle
// (which has room for about 30 characters in a small window).
struct LiveMarker {
  std::string text;
  std::string badge;
  bool riding = false;  // the playhead rides the newest data
  bool stale = false;   // the newest data is older than kStaleAfterS
  bool ended = false;   // the recording ended: the experiment is an ordinary one now
};

// The marker for `edge`, the playhead at `shown_s` (riding the edge or not) and the server's clock
// `server_now_s`; nullopt when the experiment was never live (`edge` absent):
//   riding:  "LIVE · data to t = 123.4 s · 0.8 s old"                 badge "LIVE · t = 123.4 s · 0.8 s old"
//   behind:  "live experiment · 12.3 s behind the newest data (t = 123.4 s, 0.8 s old) · End: back to the live edge"
//                                                                      badge "12.3 s behind live · End"
//   ended:   "recording ended · data to t = 123.4 s"                  badge "recording ended"
// Before the first extension the age is unknown: left out at first, then, once watched_since is
// kStaleAfterS ago, "no new data for 12 s" (stale).
std::optional<LiveMarker> MarkLiveEdge(const std::optional<LiveEdge>& edge, bool riding, double shown_s,
                                       double server_now_s);

}  // namespace ts::viewer
