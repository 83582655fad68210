// The JSON route format: waypoints as objects or as [x, y, z(, t)] arrays, bare or under "waypoints".
#include <array>
#include <optional>

#include "route_formats.h"
#include "text_file.h"
#include "ts/import/route.h"
#include "ts/json.h"

namespace ts::import {
namespace {

constexpr std::array<std::string_view, 4> kFields = {"x_m", "y_m", "z_m", "t_s"};

// A waypoint object is 5 values and an array 5 too, so a route at the waypoint limit fits well
// within this; it bounds the memory a hostile file can take before the waypoints are counted.
constexpr JsonLimits kLimits{kMaxRouteBytes, 64, 1'000'000};

class RouteReader {
 public:
  RouteReader(std::string_view text, std::string_view name, const JsonDocument& document)
      : text_(text), name_(name), document_(document) {}

  Result<std::vector<core::Waypoint>> Read() {
    const Json& root = document_.root();
    const Json* list = &root;
    if (root.is_object()) {
      const auto found = root.find("waypoints");
      if (found == root.end())
        return Fail(root, "missing key waypoints (a route is an array of waypoints or an object holding one)");
      list = &*found;
    }
    if (!list->is_array())
      return Fail(*list, std::string(list == &root ? "" : "key waypoints: ") + "expected an array, got " +
                             std::string(JsonTypeName(*list)));
    const Json& items = *list;
    if (items.empty()) return Fail(items, "no waypoints");
    if (items.size() > kMaxRouteWaypoints)
      return JsonErrorAt(StatusCode::kResourceExhausted, name_, text_, document_.offset(items[kMaxRouteWaypoints]),
                         "more than " + std::to_string(kMaxRouteWaypoints) + " waypoints");

    const Json& first = items.front();
    if (!first.is_object() && !first.is_array())
      return Fail(first, "waypoint 1: expected an object or an array of 3 or 4 numbers, got " +
                             std::string(JsonTypeName(first)));
    objects_ = first.is_object();
    timed_ = objects_ ? first.contains("t_s") : first.size() == 4;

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
  Status Fail(const Json& value, std::string_view message) const { return Fail(document_.offset(value), message); }
  static std::string Prefix(std::size_t index, std::string_view field = {}) {
    std::string out = "waypoint " + std::to_string(index) + ": ";
    if (!field.empty()) out += "field " + std::string(field) + ": ";
    return out;
  }

  // The number `value` holds, or the error naming waypoint `index` and its field `k`.
  Result<double> Number(const Json& value, std::size_t index, std::size_t k) const {
    if (!value.is_number())
      return Fail(value, Prefix(index, kFields[k]) + "expected a number, got " + std::string(JsonTypeName(value)));
    return value.get<double>();
  }

  Result<Timed> ReadWaypoint(const Json& item, std::size_t index) const {
    if (objects_ ? !item.is_object() : !item.is_array())
      return Fail(item, Prefix(index) + "expected " + (objects_ ? "an object" : "an array") + " like waypoint 1, got " +
                            std::string(JsonTypeName(item)));
    std::array<const Json*, 4> fields{};
    if (objects_) {
      for (auto member = item.begin(); member != item.end(); ++member) {
        bool known = false;
        for (std::size_t k = 0; k < kFields.size(); ++k)
          if (member.key() == kFields[k]) {
            fields[k] = &member.value();
            known = true;
          }
        if (!known)
          return Fail(document_.key_offset(member.value()), Prefix(index) + "unknown key " + Quote(member.key()) +
                                                                " (a waypoint has x_m, y_m, z_m and optionally t_s)");
      }
      for (std::size_t k = 0; k < 3; ++k)
        if (fields[k] == nullptr) return Fail(item, Prefix(index) + "missing key " + std::string(kFields[k]));
      if (timed_ && fields[3] == nullptr)
        return Fail(item, Prefix(index) + "missing key t_s (waypoint 1 has a time, so every waypoint needs one)");
      if (!timed_ && fields[3] != nullptr)
        return Fail(*fields[3], Prefix(index, "t_s") + "waypoint 1 has no time, so no waypoint may have one");
    } else {
      const Json& numbers = item;
      const std::size_t expected = timed_ ? 4 : 3;
      if (numbers.size() != 3 && numbers.size() != 4)
        return Fail(item, Prefix(index) + "expected [x, y, z] or [x, y, z, t], got " + std::to_string(numbers.size()) +
                              " elements");
      if (numbers.size() != expected)
        return Fail(item, Prefix(index) + "expected " + std::to_string(expected) + " elements like waypoint 1, got " +
                              std::to_string(numbers.size()));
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
      out.time_offset = document_.offset(*fields[3]);
    }
    return out;
  }

  std::string_view text_;
  std::string_view name_;
  const JsonDocument& document_;
  bool objects_ = false;  // the waypoints are objects (like waypoint 1), else arrays
  bool timed_ = false;
};

}  // namespace

Result<std::vector<core::Waypoint>> ParseRouteJson(std::string_view text, std::string_view name) {
  Result<JsonDocument> document = ParseJson(text, name, kLimits);
  if (!document.ok()) return document.status();
  return RouteReader(text, name, *document).Read();
}

}  // namespace ts::import
