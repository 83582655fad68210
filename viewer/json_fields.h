// Reading the viewer's small JSON files (tours, saved viewpoints) once parsed into a
// google::protobuf::Struct: numbers and [x, y, z] arrays by key, each error naming the file and
// the field ("NAME: keyframes[2].position: ..."). Plain helper, thread-safe.
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <google/protobuf/struct.pb.h>

#include "ts/status.h"

namespace ts::viewer {

class FieldReader {
 public:
  explicit FieldReader(std::string name) : name_(std::move(name)) {}
  Status Error(const std::string& field, const std::string& what) const {
    return Status::InvalidArgument(name_ + ": " + field + ": " + what);
  }
  Result<double> Number(const google::protobuf::Struct& object, const std::string& key, const std::string& field) const {
    auto it = object.fields().find(key);
    if (it == object.fields().end()) return Error(field, "missing");
    if (it->second.kind_case() != google::protobuf::Value::kNumberValue) return Error(field, "not a number");
    return it->second.number_value();
  }
  Result<glm::vec3> Vec3(const google::protobuf::Struct& object, const std::string& key, const std::string& field) const {
    auto it = object.fields().find(key);
    if (it == object.fields().end()) return Error(field, "missing");
    if (it->second.kind_case() != google::protobuf::Value::kListValue || it->second.list_value().values_size() != 3) {
      return Error(field, "not an array of 3 numbers [x, y, z] in metres");
    }
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
      const google::protobuf::Value& c = it->second.list_value().values(i);
      if (c.kind_case() != google::protobuf::Value::kNumberValue) return Error(field, "not an array of 3 numbers [x, y, z] in metres");
      v[i] = static_cast<float>(c.number_value());
    }
    return v;
  }

 private:
  std::string name_;
};

}  // namespace ts::viewer
