#include "tour_writer.h"

#include <algorithm>
#include <fstream>
#include <system_error>

#include "json_fields.h"

namespace ts::viewer {

std::string TourJson(const Tour& tour) {
  Json keyframes = Json::array();
  for (const TourKeyframe& k : tour.keyframes)
    keyframes.push_back(
        {{"at_s", k.at_s}, {"t_s", k.t_s}, {"position", JsonVec3(k.position)}, {"look_at", JsonVec3(k.look_at)}});
  return JsonFileText({{"fps", tour.fps}, {"keyframes", std::move(keyframes)}});
}

Status WriteFileWhole(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) return Status::IoError(temporary.string() + ": cannot be written");
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) return Status::IoError(path.string() + ": cannot be written: " + ec.message());
  return Status::Ok();
}

Status WriteTour(const Tour& tour, const std::filesystem::path& path) {
  if (tour.keyframes.empty()) return Status::InvalidArgument(path.string() + ": a tour needs a keyframe (key K)");
  return WriteFileWhole(path, TourJson(tour));
}

void TourRecorder::Add(double wall_s, double t_s, const glm::vec3& position, const glm::vec3& look_at) {
  if (tour_.keyframes.empty()) first_wall_s_ = wall_s;
  double at_s = wall_s - first_wall_s_;
  if (!tour_.keyframes.empty()) at_s = std::max(at_s, tour_.keyframes.back().at_s + 1.0 / tour_.fps);
  tour_.keyframes.push_back({at_s, t_s, position, look_at});
}

}  // namespace ts::viewer
