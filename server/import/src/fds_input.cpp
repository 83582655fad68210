#include "fds_input.h"

#include <algorithm>
#include <cctype>

#include "numbers.h"
#include "text_file.h"

namespace ts::import::fds {
namespace {

namespace fs = std::filesystem;

std::string Upper(std::string_view s) {
  std::string out(Trim(s));
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::optional<double> OptionalNumber(const NamelistRecord& r, std::string_view name, const fs::path& path,
                                     Status& error) {
  const NamelistParam* p = r.Find(name);
  if (p == nullptr) return std::nullopt;
  Result<std::vector<double>> v = NumbersOf(r, *p, 1, path);
  if (!v.ok()) {
    error = v.status();
    return std::nullopt;
  }
  return v->front();
}

// The box a &VENT MB= names: one face of the whole domain.
std::optional<Box> FaceOf(std::string_view mb, const Box& domain) {
  static constexpr std::array<std::string_view, 6> kFaces = {"XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"};
  for (std::size_t f = 0; f < kFaces.size(); ++f) {
    if (mb != kFaces[f]) continue;
    Box b = domain;
    std::size_t axis = f / 2;
    double at = (f % 2 == 0) ? domain.lo[axis] : domain.hi[axis];
    b.lo[axis] = b.hi[axis] = at;
    return b;
  }
  return std::nullopt;
}

}  // namespace

Box Box::FromXb(const std::vector<double>& xb) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::min(xb[2 * a], xb[2 * a + 1]);
    b.hi[a] = std::max(xb[2 * a], xb[2 * a + 1]);
  }
  return b;
}

void Box::Grow(const Box& o) {
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::min(lo[a], o.lo[a]);
    hi[a] = std::max(hi[a], o.hi[a]);
  }
}

Result<FdsInput> CollectFdsInput(const std::vector<NamelistRecord>& records, const fs::path& path) {
  FdsInput in;
  Status error;
  for (const NamelistRecord& r : records) {
    if (r.group == "MESH") {
      const NamelistParam* xb = r.Find("XB");
      if (xb == nullptr) return ErrorAt(path, r.line, "&MESH XB: required parameter missing");
      Result<std::vector<double>> v = NumbersOf(r, *xb, 6, path);
      if (!v.ok()) return v.status();
      Mesh m{Box::FromXb(*v), {}};
      if (const NamelistParam* ijk = r.Find("IJK")) {
        Result<std::vector<double>> n = NumbersOf(r, *ijk, 3, path);
        if (!n.ok()) return n.status();
        for (int a = 0; a < 3; ++a)
          if ((*n)[a] > 0) m.cell[a] = (m.box.hi[a] - m.box.lo[a]) / (*n)[a];
      }
      in.meshes.push_back(m);
    } else if (r.group == "HEAD") {
      if (auto chid = r.String("CHID")) in.chid = std::string(Trim(*chid));
      if (auto title = r.String("TITLE")) in.title = std::string(Trim(*title));
    } else if (r.group == "MISC") {
      in.tmpa = OptionalNumber(r, "TMPA", path, error);
      in.visibility_factor = OptionalNumber(r, "VISIBILITY_FACTOR", path, error);
      in.maximum_visibility = OptionalNumber(r, "MAXIMUM_VISIBILITY", path, error);
    } else if (r.group == "SURF") {
      auto id = r.String("ID");
      if (!id) continue;
      Surf s;
      s.hrrpua = OptionalNumber(r, "HRRPUA", path, error);
      s.mlrpua = OptionalNumber(r, "MLRPUA", path, error);
      s.vel = OptionalNumber(r, "VEL", path, error);
      in.surfs[Upper(*id)] = s;
    } else if (r.group == "DEVC") {
      Device d;
      d.line = r.line;
      d.id = std::string(Trim(r.String("ID").value_or("")));
      d.quantity = Upper(r.String("QUANTITY").value_or(""));
      d.spec_id = Upper(r.String("SPEC_ID").value_or(""));
      if (const NamelistParam* xyz = r.Find("XYZ")) {
        Result<std::vector<double>> v = NumbersOf(r, *xyz, 3, path);
        if (!v.ok()) return v.status();
        d.xyz = {(*v)[0], (*v)[1], (*v)[2]};
      } else if (const NamelistParam* xb = r.Find("XB")) {
        // A line or volume device: stand it at the centre of its box.
        Result<std::vector<double>> v = NumbersOf(r, *xb, 6, path);
        if (!v.ok()) return v.status();
        Box b = Box::FromXb(*v);
        d.xyz = {(b.lo[0] + b.hi[0]) / 2, (b.lo[1] + b.hi[1]) / 2, (b.lo[2] + b.hi[2]) / 2};
      } else {
        in.device_notes.push_back("&DEVC " + d.id + " (line " + std::to_string(r.line) + ") has no XYZ or XB: skipped");
        continue;
      }
      in.devices.push_back(std::move(d));
    }
    if (!error.ok()) return error;
  }
  // Vents and obstructions need the domain (MB= faces), so they come once the meshes are known.
  if (in.meshes.empty()) return ErrorAt(path, 0, "no &MESH record: the tunnel box cannot be found");
  in.domain = in.meshes.front().box;
  for (const Mesh& m : in.meshes) in.domain.Grow(m.box);
  const Box& domain = in.domain;
  for (const NamelistRecord& r : records) {
    if (r.group != "VENT" && r.group != "OBST") continue;
    Patch p;
    p.group = r.group;
    p.line = r.line;
    if (const NamelistParam* xb = r.Find("XB")) {
      Result<std::vector<double>> v = NumbersOf(r, *xb, 6, path);
      if (!v.ok()) return v.status();
      p.box = Box::FromXb(*v);
    } else if (auto mb = r.String("MB"); mb && FaceOf(Upper(*mb), domain)) {
      p.box = *FaceOf(Upper(*mb), domain);
    } else {
      continue;
    }
    for (std::string_view key : {"SURF_ID", "SURF_IDS", "SURF_ID6"})
      if (const NamelistParam* s = r.Find(key))
        for (const NamelistValue& v : s->values) p.surf_ids.push_back(Upper(v.text));
    in.patches.push_back(std::move(p));
  }
  return in;
}

}  // namespace ts::import::fds
