// The viewer's small JSON files (tours, saved viewpoints) through ts/json.h: the root object of a
// file, numbers and [x, y, z] arrays read by key with each error naming the file and the field
// ("NAME: keyframes[2].position: ..."), and [x, y, z] written so that it reads back to the same
// floats. Plain helpers, thread-safe.
#pragma once

#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "ts/json.h"
#include "ts/status.h"

namespace ts::viewer {

// The document `text` holds when its root is an object; else kInvalidArgument "NAME: not a JSON
// object" (with ": LINE:COLUMN: what" when the text is not JSON at all).
Result<JsonDocument> ParseJsonObject(std::string_view text, const std::string& name);

class FieldReader {
 public:
  explicit FieldReader(std::string name) : name_(std::move(name)) {}
  Status Error(const std::string& field, const std::string& what) const;
  Result<double> Number(const Json& object, const std::string& key, const std::string& field) const;
  Result<glm::vec3> Vec3(const Json& object, const std::string& key, const std::string& field) const;

 private:
  std::string name_;
};

// [x, y, z], each the shortest decimal that reads back to the same float (1.7f as 1.7, where the
// float's exact value would print as 1.7000000476837158).
Json JsonVec3(const glm::vec3& v);

// `document` as the viewer writes its files: two-space indents, a final line break, strings with
// ill-formed UTF-8 written with U+FFFD (they cannot come from a file we read).
std::string JsonFileText(const Json& document);

}  // namespace ts::viewer
