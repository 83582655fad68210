#include "viewpoints.h"

#include <fstream>
#include <sstream>

#include "json_fields.h"
#include "tour_writer.h"

namespace ts::viewer {

std::filesystem::path DefaultViewpointsFile(const std::string& experiment) {
  return std::filesystem::path("var") / ("viewpoints-" + experiment + ".json");
}

std::string ViewpointsJson(const Viewpoints& viewpoints) {
  Json list = Json::array();
  for (int i = 0; i < kViewpointSlots; ++i) {
    const auto& v = viewpoints.slots[static_cast<std::size_t>(i)];
    if (!v) continue;
    list.push_back(
        {{"slot", i + 1}, {"position", JsonVec3(v->position)}, {"look_at", JsonVec3(v->look_at)}, {"t_s", v->t_s}});
  }
  return JsonFileText({{"experiment", viewpoints.experiment}, {"viewpoints", std::move(list)}});
}

Result<Viewpoints> ParseViewpoints(std::string_view text, const std::string& name) {
  Result<JsonDocument> document = ParseJsonObject(text, name);
  if (!document.ok()) return document.status();
  const Json& root = document->root();
  FieldReader read(name);
  Viewpoints viewpoints;
  const auto experiment = root.find("experiment");
  if (experiment == root.end() || !experiment->is_string()) return read.Error("experiment", "missing or not a string");
  viewpoints.experiment = experiment->get<std::string>();
  const auto list = root.find("viewpoints");
  if (list == root.end() || !list->is_array()) return read.Error("viewpoints", "missing or not an array");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string at = "viewpoints[" + std::to_string(i) + "]";
    const Json& object = (*list)[i];
    if (!object.is_object()) return read.Error(at, "not an object");
    auto slot = read.Number(object, "slot", at + ".slot");
    if (!slot.ok()) return slot.status();
    if (*slot < 1 || *slot > kViewpointSlots || *slot != static_cast<int>(*slot)) {
      return read.Error(at + ".slot", "not a whole number from 1 to 9");
    }
    Viewpoint v;
    auto position = read.Vec3(object, "position", at + ".position");
    if (!position.ok()) return position.status();
    auto look_at = read.Vec3(object, "look_at", at + ".look_at");
    if (!look_at.ok()) return look_at.status();
    auto t_s = read.Number(object, "t_s", at + ".t_s");
    if (!t_s.ok()) return t_s.status();
    if (*position == *look_at) return read.Error(at + ".look_at", "is the same point as position");
    auto& stored = viewpoints.slots[static_cast<std::size_t>(*slot) - 1];
    if (stored) return read.Error(at + ".slot", "slot " + std::to_string(static_cast<int>(*slot)) + " given twice");
    stored = Viewpoint{*position, *look_at, *t_s};
  }
  return viewpoints;
}

Result<Viewpoints> ReadViewpoints(const std::filesystem::path& path, const std::string& experiment) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    Viewpoints none;
    none.experiment = experiment;
    return none;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseViewpoints(text.str(), path.string());
}

Status WriteViewpoints(const Viewpoints& viewpoints, const std::filesystem::path& path) {
  return WriteFileWhole(path, ViewpointsJson(viewpoints));
}

}  // namespace ts::viewer
