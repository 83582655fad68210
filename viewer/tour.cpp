#include "tour.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "json_fields.h"

namespace ts::viewer {
namespace {

glm::vec3 CatmullRom(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec3& p3, float u) {
  const float u2 = u * u, u3 = u2 * u;
  return 0.5f * (2.0f * p1 + (p2 - p0) * u + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * u2 +
                 (3.0f * p1 - p0 - 3.0f * p2 + p3) * u3);
}

}  // namespace

int Tour::frame_count() const {
  const double duration = keyframes.back().at_s - keyframes.front().at_s;
  return static_cast<int>(std::lround(duration * fps)) + 1;
}

TourPose Tour::Frame(int i) const { return At(keyframes.front().at_s + i / fps); }

TourPose Tour::At(double at_s) const {
  const auto& k = keyframes;
  if (k.size() == 1 || at_s <= k.front().at_s) return {k.front().position, k.front().look_at, k.front().t_s};
  if (at_s >= k.back().at_s) return {k.back().position, k.back().look_at, k.back().t_s};
  const auto next = std::upper_bound(k.begin(), k.end(), at_s, [](double t, const TourKeyframe& key) {
    return t < key.at_s;
  });
  const std::size_t i2 = static_cast<std::size_t>(next - k.begin());
  const std::size_t i1 = i2 - 1;
  const std::size_t i0 = i1 == 0 ? 0 : i1 - 1;
  const std::size_t i3 = std::min(i2 + 1, k.size() - 1);
  const double s = (at_s - k[i1].at_s) / (k[i2].at_s - k[i1].at_s);
  const auto u = static_cast<float>(s);
  TourPose pose;
  pose.position = CatmullRom(k[i0].position, k[i1].position, k[i2].position, k[i3].position, u);
  pose.look_at = CatmullRom(k[i0].look_at, k[i1].look_at, k[i2].look_at, k[i3].look_at, u);
  pose.t_s = k[i1].t_s + s * (k[i2].t_s - k[i1].t_s);
  // A spline through two close keys can bring the eye onto its target; look on along the path.
  if (glm::length(pose.look_at - pose.position) < 1e-3f) pose.look_at = pose.position + glm::vec3(1, 0, 0);
  return pose;
}

Result<Tour> ParseTour(std::string_view text, const std::string& name) {
  Result<JsonDocument> document = ParseJsonObject(text, name);
  if (!document.ok()) return document.status();
  const Json& root = document->root();
  FieldReader read(name);
  Tour tour;
  auto fps = read.Number(root, "fps", "fps");
  if (!fps.ok()) return fps.status();
  if (!(*fps > 0 && *fps <= 240)) return read.Error("fps", "must be above 0 and at most 240");
  tour.fps = *fps;
  const auto list = root.find("keyframes");
  if (list == root.end()) return read.Error("keyframes", "missing");
  if (!list->is_array() || list->empty()) return read.Error("keyframes", "not a non-empty array");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string at = "keyframes[" + std::to_string(i) + "]";
    const Json& object = (*list)[i];
    if (!object.is_object()) return read.Error(at, "not an object");
    for (const auto& [key, value] : object.items()) {
      if (key != "at_s" && key != "t_s" && key != "position" && key != "look_at") {
        return read.Error(at + "." + key, "unknown field (at_s, t_s, position, look_at)");
      }
    }
    TourKeyframe key;
    auto at_s = read.Number(object, "at_s", at + ".at_s");
    if (!at_s.ok()) return at_s.status();
    auto t_s = read.Number(object, "t_s", at + ".t_s");
    if (!t_s.ok()) return t_s.status();
    auto position = read.Vec3(object, "position", at + ".position");
    if (!position.ok()) return position.status();
    auto look_at = read.Vec3(object, "look_at", at + ".look_at");
    if (!look_at.ok()) return look_at.status();
    if (*position == *look_at) return read.Error(at + ".look_at", "is the same point as position");
    if (!tour.keyframes.empty() && *at_s <= tour.keyframes.back().at_s) {
      return read.Error(at + ".at_s", "must be greater than the keyframe before's (" +
                                          std::to_string(tour.keyframes.back().at_s) + ")");
    }
    tour.keyframes.push_back({*at_s, *t_s, *position, *look_at});
  }
  for (const auto& [key, value] : root.items()) {
    if (key != "fps" && key != "keyframes") return read.Error(key, "unknown field (fps, keyframes)");
  }
  return tour;
}

Result<Tour> ReadTour(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseTour(text.str(), path.string());
}

Tour BenchmarkTour(const render::TunnelScene& scene, double start_s, double end_s) {
  const glm::vec3 size = scene.tunnel_size_m;
  const float ls = render::LengthScale(scene);  // a model tunnel: the same views, scaled
  const float eye = std::min(1.7f * ls, 0.5f * size.z);
  const float fire_x = scene.fire_base_centre_m.x;
  const float x0 = std::min(5.0f * ls, 0.25f * size.x);
  const float x1 = std::min(size.x - ls, fire_x + 0.15f * size.x);
  // The hot phase where the record has one: 900 s to 1200 s, else its second half.
  double t0 = 900, t1 = 1200;
  if (t1 > end_s || t0 < start_s) t0 = start_s + 0.5 * (end_s - start_s), t1 = end_s;
  Tour tour;
  tour.fps = 30;
  constexpr int kKeys = 6;
  for (int i = 0; i < kKeys; ++i) {
    const float s = static_cast<float>(i) / (kKeys - 1);
    const float x = x0 + s * (x1 - x0);
    const float y = (i % 2 == 0 ? 0.2f : -0.2f) * size.y;
    TourKeyframe key;
    key.at_s = 10.0 * s;
    key.t_s = t0 + s * (t1 - t0);
    key.position = {x, y, eye};
    key.look_at = {x + 40.0f * ls, -0.5f * y, eye + (i % 3 == 1 ? ls : 0.0f)};
    tour.keyframes.push_back(key);
  }
  return tour;
}

}  // namespace ts::viewer
