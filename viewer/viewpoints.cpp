#include "viewpoints.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include "json_fields.h"
#include "tour_writer.h"

namespace ts::viewer {
namespace {

using google::protobuf::Value;

// A JSON string literal of `text` (names are plain, but quotes and control bytes are escaped).
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\', out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::filesystem::path DefaultViewpointsFile(const std::string& experiment) {
  return std::filesystem::path("var") / ("viewpoints-" + experiment + ".json");
}

std::string ViewpointsJson(const Viewpoints& viewpoints) {
  std::string json = "{\"experiment\": " + Quoted(viewpoints.experiment) + ", \"viewpoints\": [";
  bool first = true;
  for (int i = 0; i < kViewpointSlots; ++i) {
    const auto& v = viewpoints.slots[static_cast<std::size_t>(i)];
    if (!v) continue;
    char t[40];
    std::snprintf(t, sizeof t, "%.17g", v->t_s);
    json += first ? "\n  " : ",\n  ";
    first = false;
    json += "{\"slot\": " + std::to_string(i + 1) + ", \"position\": " + JsonVec3(v->position) +
            ", \"look_at\": " + JsonVec3(v->look_at) + ", \"t_s\": " + t + "}";
  }
  return json + "\n]}\n";
}

Result<Viewpoints> ParseViewpoints(std::string_view text, const std::string& name) {
  google::protobuf::Struct root;
  auto parsed = google::protobuf::util::JsonStringToMessage(std::string(text), &root);
  if (!parsed.ok()) return Status::InvalidArgument(name + ": not a JSON object: " + std::string(parsed.message()));
  FieldReader read(name);
  Viewpoints viewpoints;
  auto experiment = root.fields().find("experiment");
  if (experiment == root.fields().end() || experiment->second.kind_case() != Value::kStringValue) {
    return read.Error("experiment", "missing or not a string");
  }
  viewpoints.experiment = experiment->second.string_value();
  auto list = root.fields().find("viewpoints");
  if (list == root.fields().end() || list->second.kind_case() != Value::kListValue) {
    return read.Error("viewpoints", "missing or not an array");
  }
  const auto& values = list->second.list_value().values();
  for (int i = 0; i < values.size(); ++i) {
    const std::string at = "viewpoints[" + std::to_string(i) + "]";
    if (values[i].kind_case() != Value::kStructValue) return read.Error(at, "not an object");
    const auto& object = values[i].struct_value();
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
