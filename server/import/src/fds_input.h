// The parts of an FDS input file that the importer uses, gathered from its namelist records:
// &HEAD CHID/TITLE, the &MESH boxes (and their union), &SURF fire and velocity parameters, the
// &VENT/&OBST boxes with their SURF IDs, &MISC constants and the &DEVC devices. Values stay in
// FDS coordinates and spelling (names upper-cased). Pure, thread-safe.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fds_namelist.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::import::fds {

// An axis-aligned box in FDS coordinates: lo/hi per axis x, y, z.
struct Box {
  std::array<double, 3> lo{}, hi{};
  // From FDS's XB=x1,x2,y1,y2,z1,z2 (either order per axis). REQUIRES: 6 numbers.
  static Box FromXb(const std::vector<double>& xb);
  void Grow(const Box& other);
};

struct Mesh {
  Box box;
  std::array<double, 3> cell{};  // cell size per axis; 0 when IJK is absent
};

struct Surf {
  std::optional<double> hrrpua, mlrpua, vel;
};

struct Patch {  // a &VENT or &OBST with the boxes and SURF IDs that matter here
  std::string group;
  std::size_t line = 0;
  Box box;
  std::vector<std::string> surf_ids;
};

struct Device {
  std::string id;
  std::size_t line = 0;
  core::Vec3 xyz;
  std::string quantity;  // upper case
  std::string spec_id;   // upper case
};

struct FdsInput {
  std::string chid;
  std::optional<std::string> title;
  std::vector<Mesh> meshes;
  Box domain;  // the union of the meshes
  std::map<std::string, Surf> surfs;
  std::vector<Patch> patches;
  std::vector<Device> devices;
  std::optional<double> tmpa, visibility_factor, maximum_visibility;
  std::vector<std::string> device_notes;  // devices without a position
};

// Errors name the file, the line and "&GROUP PARAM": a bad number, a &MESH without XB, no &MESH.
Result<FdsInput> CollectFdsInput(const std::vector<NamelistRecord>& records, const std::filesystem::path& path);

}  // namespace ts::import::fds
