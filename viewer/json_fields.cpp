#include "json_fields.h"

#include <charconv>

namespace ts::viewer {
namespace {

// The shortest decimal that reads back to `f`, as a double; double(f) itself where that decimal
// would round to another float on the way back through a double (it never does in practice).
double ShortestFloat(float f) {
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, f);
  double value = 0;
  const auto read = std::from_chars(text, written.ptr, value);
  if (written.ec != std::errc() || read.ec != std::errc() || static_cast<float>(value) != f)
    return static_cast<double>(f);
  return value;
}

}  // namespace

Result<JsonDocument> ParseJsonObject(std::string_view text, const std::string& name) {
  // Unnamed, the error reads "LINE:COLUMN: what", to follow "NAME: not a JSON object: ".
  Result<JsonDocument> document = ParseJson(text, {});
  if (!document.ok()) return Status::InvalidArgument(name + ": not a JSON object: " + document.status().message());
  if (!document->root().is_object()) return Status::InvalidArgument(name + ": not a JSON object");
  return document;
}

Status FieldReader::Error(const std::string& field, const std::string& what) const {
  return Status::InvalidArgument(name_ + ": " + field + ": " + what);
}

Result<double> FieldReader::Number(const Json& object, const std::string& key, const std::string& field) const {
  const auto it = object.find(key);
  if (it == object.end()) return Error(field, "missing");
  if (!it->is_number()) return Error(field, "not a number");
  return it->get<double>();
}

Result<glm::vec3> FieldReader::Vec3(const Json& object, const std::string& key, const std::string& field) const {
  const auto it = object.find(key);
  if (it == object.end()) return Error(field, "missing");
  const std::string what = "not an array of 3 numbers [x, y, z] in metres";
  if (!it->is_array() || it->size() != 3) return Error(field, what);
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) {
    const Json& c = (*it)[static_cast<std::size_t>(i)];
    if (!c.is_number()) return Error(field, what);
    v[i] = static_cast<float>(c.get<double>());
  }
  return v;
}

Json JsonVec3(const glm::vec3& v) { return Json::array({ShortestFloat(v.x), ShortestFloat(v.y), ShortestFloat(v.z)}); }

std::string JsonFileText(const Json& document) {
  return document.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace ts::viewer
