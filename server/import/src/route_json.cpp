// The JSON route format: waypoints as objects or as [x, y, z(, t)] arrays, bare or under "waypoints".
#include <array>
#include <optional>

#include "json.h"
#include "route_formats.h"
#include "text_file.h"
#include "ts/import/route.h"

namespace ts::import {
namespace {

constexpr std::array<std::string_view, 4> kFields = {"x_m", "y_m", "z_m", "t_s"};

// A waypoint object is 5 values and an array 5 too, so a route at the waypoint limit fits well
// within this; it bounds the memory a hostile file can take before the waypoints are counted.
constexpr JsonLimits kLimits{kMaxRouteBytes, 64, 1'000'000};

class RouteReader {
 public:
  RouteReader(std::string_view text, std::string_view name) : text_(text), name_(name) {}

  Result<std::vector<core::Waypoint>> Read(const JsonValue& root) {
    const JsonValue* list = &root;
    if (root.type() == JsonType::kObject) {
      list = root.Find("waypoints");
      if (list == nullptr)
        return Fail(root.offset(), "missing key waypoints (a route is an array of waypoints or an object holding one)");
    }
    if (list->type() != JsonType::kArray)
      return Fail(list->offset(), std::string(list == &root ? "" : "key waypoints: ") + "expected an array, got " +
                                      std::string(JsonTypeName(list->type())));
    const JsonValue::Array& items = list->array();
    if (items.empty()) return Fail(list->offset(), "no waypoints");
    if (items.size() > kMaxRouteWaypoints)
      return JsonErrorAt(StatusCode::kResourceExhausted, name_, text_, items[kMaxRouteWaypoints].offset(),
                         "more than " + std::to_string(kMaxRouteWaypoints) + " waypoints");

    form_ = items.front().type();
    if (form_ != JsonType::kObject && form_ != JsonType::kArray)
      return Fail(items.front().offset(), "waypoint 1: expected an object or an array of 3 or 4 numbers, got " +
                                              std::string(JsonTypeName(form_)));
    timed_ = form_ == JsonType::kObject ? items.front().Find("t_s") != nullptr : items.front().array().size() == 4;

    std::vector<core::Waypoint> waypoints;
    waypoints.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      Result<Timed> waypoint = ReadWaypoint(items[i], i + 1);
      if (!waypoint.ok()) return waypoint.status();
      const Timed& w = *waypoint;
      if (w.waypoint.time_s && !waypoints.empty() && *w.waypoint.time_s < *waypoints.back().time_s)
        return Fail(w.time_offset, Prefix(i + 1, "t_s") + TimeBeforePrevious(*w.waypoint.time_s, *waypoints.back().time_s));
      waypoints.push_back(w.waypoint);
    }
    return waypoints;
  }

 private:
  struct Timed {
    core::Waypoint waypoint;
    std::size_t time_offset = 0;  // where the time is spelled, for the ordering error
  };

  Status Fail(std::size_t offset, std::string_view message) const {
    return JsonErrorAt(StatusCode::kInvalidArgument, name_, text_, offset, message);
  }
  static std::string Prefix(std::size_t index, std::string_view field = {}) {
    std::string out = "waypoint " + std::to_string(index) + ": ";
    if (!field.empty()) out += "field " + std::string(field) + ": ";
    return out;
  }

  // The number `value` holds, or the error naming waypoint `index` and its field `k`.
  Result<double> Number(const JsonValue& value, std::size_t index, std::size_t k) const {
    if (value.type() != JsonType::kNumber)
      return Fail(value.offset(),
                  Prefix(index, kFields[k]) + "expected a number, got " + std::string(JsonTypeName(value.type())));
    return value.number();
  }

  Result<Timed> ReadWaypoint(const JsonValue& item, std::size_t index) const {
    if (item.type() != form_)
      return Fail(item.offset(), Prefix(index) + "expected " + std::string(JsonTypeName(form_)) + " like waypoint 1, got " +
                                     std::string(JsonTypeName(item.type())));
    std::array<const JsonValue*, 4> fields{};
    if (form_ == JsonType::kObject) {
      for (const JsonMember& member : item.object()) {
        bool known = false;
        for (std::size_t k = 0; k < kFields.size(); ++k)
          if (member.key == kFields[k]) {
            fields[k] = &member.value;
            known = true;
          }
        if (!known)
          return Fail(member.key_offset, Prefix(index) + "unknown key " + Quote(member.key) +
                                             " (a waypoint has x_m, y_m, z_m and optionally t_s)");
      }
      for (std::size_t k = 0; k < 3; ++k)
        if (fields[k] == nullptr) return Fail(item.offset(), Prefix(index) + "missing key " + std::string(kFields[k]));
      if (timed_ && fields[3] == nullptr)
        return Fail(item.offset(), Prefix(index) + "missing key t_s (waypoint 1 has a time, so every waypoint needs one)");
      if (!timed_ && fields[3] != nullptr)
        return Fail(fields[3]->offset(), Prefix(index, "t_s") + "waypoint 1 has no time, so no waypoint may have one");
    } else {
      const JsonValue::Array& numbers = item.array();
      const std::size_t expected = timed_ ? 4 : 3;
      if (numbers.size() != 3 && numbers.size() != 4)
        return Fail(item.offset(), Prefix(index) + "expected [x, y, z] or [x, y, z, t], got " +
                                       std::to_string(numbers.size()) + " elements");
      if (numbers.size() != expected)
        return Fail(item.offset(), Prefix(index) + "expected " + std::to_string(expected) +
                                       " elements like waypoint 1, got " + std::to_string(numbers.size()));
      for (std::size_t k = 0; k < numbers.size(); ++k) fields[k] = &numbers[k];
    }

    Timed out;
    std::array<double, 4> v{};
    for (std::size_t k = 0; k < (timed_ ? 4 : 3); ++k) {
      Result<double> number = Number(*fields[k], index, k);
      if (!number.ok()) return number.status();
      v[k] = *number;
    }
    out.waypoint.position = {v[0], v[1], v[2]};
    if (timed_) {
      out.waypoint.time_s = v[3];
      out.time_offset = fields[3]->offset();
    }
    return out;
  }

  std::string_view text_;
  std::string_view name_;
  JsonType form_ = JsonType::kArray;
  bool timed_ = false;
};

}  // namespace

Result<std::vector<core::Waypoint>> ParseRouteJson(std::string_view text, std::string_view name) {
  Result<JsonValue> root = ParseJson(text, name, kLimits);
  if (!root.ok()) return root.status();
  return RouteReader(text, name).Read(*root);
}

}  // namespace ts::import
