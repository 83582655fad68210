#include "tour_writer.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <system_error>

namespace ts::viewer {
namespace {

std::string Number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

std::string JsonVec3(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.9g, %.9g, %.9g]", static_cast<double>(v.x), static_cast<double>(v.y),
                static_cast<double>(v.z));
  return text;
}

std::string TourJson(const Tour& tour) {
  std::string json = "{\"fps\": " + Number(tour.fps) + ", \"keyframes\": [";
  for (std::size_t i = 0; i < tour.keyframes.size(); ++i) {
    const TourKeyframe& k = tour.keyframes[i];
    json += i == 0 ? "\n  " : ",\n  ";
    json += "{\"at_s\": " + Number(k.at_s) + ", \"t_s\": " + Number(k.t_s) + ", \"position\": " + JsonVec3(k.position) +
            ", \"look_at\": " + JsonVec3(k.look_at) + "}";
  }
  return json + "\n]}\n";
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
