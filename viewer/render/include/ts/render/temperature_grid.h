// One keyframe on a regular grid, as the server sends it: the temperature, and any other fields the
// viewer asked for, each laid out x outermost, z innermost, index = (i*ny + j)*nz + k; NaN where
// the field is unknown. Plain value.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace ts::render {

struct TemperatureGrid {
  double time_s = 0;
  glm::vec3 origin_m{0.0f};
  glm::vec3 spacing_m{0.0f};
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> values_c;
  // Other fields by their wire names ("optical_density" and "extinction" in 1/m, "visibility" in m,
  // "o2" and "co2" in %, "co" in ppm), each of size() values or absent.
  std::map<std::string, std::vector<float>, std::less<>> fields;

  // The values of `name` ("temperature" is values_c); null when the keyframe lacks it or its size
  // does not match the grid.
  const std::vector<float>* Field(std::string_view name) const {
    const std::vector<float>* v = &values_c;
    if (name != "temperature") {
      auto it = fields.find(name);
      v = it == fields.end() ? nullptr : &it->second;
    }
    return v != nullptr && v->size() == size() ? v : nullptr;
  }

  std::size_t size() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::size_t Index(int i, int j, int k) const {
    return (static_cast<std::size_t>(i) * ny + j) * nz + k;
  }
  glm::vec3 Point(int i, int j, int k) const {
    return origin_m + glm::vec3(i, j, k) * spacing_m;
  }
  // Whether two grids cover the same points (so that they can be interpolated vertex by vertex).
  bool SameShape(const TemperatureGrid& other) const {
    return nx == other.nx && ny == other.ny && nz == other.nz && origin_m == other.origin_m &&
           spacing_m == other.spacing_m;
  }
};

}  // namespace ts::render
