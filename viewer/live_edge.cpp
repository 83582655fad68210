#include "live_edge.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ts::viewer {

LiveEdge EdgeOf(const client::SceneExtension& extension) {
  return {extension.data.live, extension.data.until_s, extension.data.rows, extension.received_server_time_s,
          std::nullopt};
}

client::PlaybackState ExtendedClock(const client::PlaybackState& held, const client::PlaybackState& pushed) {
  if (pushed.version >= held.version) return pushed;
  client::PlaybackState out = held;
  out.end_s = std::max(held.end_s, pushed.end_s);
  return out;
}

std::string AgeText(double age_s) {
  const double age = std::isfinite(age_s) ? std::max(0.0, age_s) : 0.0;
  // Tenths while they still matter (a live edge is normally a second or two old).
  if (age < 10) return fmt::format("{:.1f} s", age);
  if (age < 60) return fmt::format("{:.0f} s", std::floor(age));
  const auto whole = static_cast<long long>(std::floor(age));
  if (whole < 3600) return fmt::format("{} min {:02} s", whole / 60, whole % 60);
  return fmt::format("{} h {:02} min", whole / 3600, (whole % 3600) / 60);
}

std::optional<LiveMarker> MarkLiveEdge(const std::optional<LiveEdge>& edge, bool riding, double shown_s,
                                       double server_now_s) {
  if (!edge) return std::nullopt;
  LiveMarker marker;
  const std::string data_to = fmt::format("t = {:.1f} s", edge->until_s);
  if (!edge->recording) {
    marker.text = "recording ended · data to " + data_to;
    marker.badge = "recording ended";
    marker.ended = true;
    return marker;
  }
  // How old the data is ("0.8 s old"), or a lower bound once nothing has come for a while.
  std::string age;
  if (edge->received_server_s) {
    const double seconds = std::max(0.0, server_now_s - *edge->received_server_s);
    marker.stale = seconds > kStaleAfterS;
    age = AgeText(seconds) + " old";
  } else if (edge->watched_since_server_s && server_now_s - *edge->watched_since_server_s > kStaleAfterS) {
    marker.stale = true;
    age = "no new data for " + AgeText(server_now_s - *edge->watched_since_server_s);
  }
  marker.riding = riding;
  if (riding) {
    marker.text = "LIVE · data to " + data_to + (age.empty() ? "" : " · " + age);
    marker.badge = "LIVE · " + data_to + (age.empty() ? "" : " · " + age);
    return marker;
  }
  const double behind = std::max(0.0, edge->until_s - shown_s);
  marker.text = fmt::format("live experiment · {:.1f} s behind the newest data ({}{}) · End: back to the live edge",
                            behind, data_to, age.empty() ? "" : ", " + age);
  marker.badge = fmt::format("{:.1f} s behind live · End", behind);
  return marker;
}

}  // namespace ts::viewer
