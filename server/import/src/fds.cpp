#include "ts/import/fds.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "experiment_toml.h"
#include "fds_devc_csv.h"
#include "fds_input.h"
#include "fds_namelist.h"
#include "numbers.h"
#include "sensors_csv.h"
#include "text_file.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;
using fds::Box;
using fds::Device;
using fds::FdsInput;
using fds::Mesh;
using fds::Patch;
using fds::Surf;

// How an FDS device becomes a sensor.
struct Mapping {
  core::SensorKind kind;
  core::Quantity quantity;
};

std::optional<Mapping> MapQuantity(const Device& d) {
  using core::Quantity;
  using core::SensorKind;
  const std::string& q = d.quantity;
  if (q == "THERMOCOUPLE" || q == "TEMPERATURE") return Mapping{SensorKind::kThermocouple, Quantity::kTemperature};
  if (q == "VOLUME FRACTION") {
    if (d.spec_id == "OXYGEN") return Mapping{SensorKind::kGasAnalyser, Quantity::kO2};
    if (d.spec_id == "CARBON DIOXIDE") return Mapping{SensorKind::kGasAnalyser, Quantity::kCo2};
    if (d.spec_id == "CARBON MONOXIDE") return Mapping{SensorKind::kGasAnalyser, Quantity::kCo};
    return std::nullopt;
  }
  if (q == "EXTINCTION COEFFICIENT") return Mapping{SensorKind::kSmokeMeter, Quantity::kExtinctionCoefficient};
  if (q == "OPTICAL DENSITY") return Mapping{SensorKind::kSmokeMeter, Quantity::kOpticalDensity};
  if (q == "VELOCITY" || q == "U-VELOCITY" || q == "V-VELOCITY" || q == "W-VELOCITY")
    return Mapping{SensorKind::kVelocityProbe, Quantity::kVelocity};
  return std::nullopt;
}

// The factor from the unit FDS wrote to the project's unit, if the pair is known.
std::optional<double> UnitFactor(core::Quantity q, std::string_view unit) {
  using core::Quantity;
  switch (q) {
    case Quantity::kTemperature:
      if (unit == "C") return 1.0;
      break;
    case Quantity::kO2:
    case Quantity::kCo2:
      if (unit == "mol/mol") return 100.0;
      if (unit == "%") return 1.0;
      if (unit == "ppm") return 1e-4;
      break;
    case Quantity::kCo:
      if (unit == "mol/mol") return 1e6;
      if (unit == "%") return 1e4;
      if (unit == "ppm") return 1.0;
      break;
    case Quantity::kOpticalDensity:
    case Quantity::kExtinctionCoefficient:
      if (unit == "1/m") return 1.0;
      break;
    case Quantity::kVelocity:
      if (unit == "m/s") return 1.0;
      break;
    case Quantity::kHeatFlux:
      break;
  }
  return std::nullopt;
}

std::string SkippedLabel(const Device& d) {
  if (d.quantity.empty()) return "without QUANTITY";
  if (d.quantity == "VOLUME FRACTION") return "VOLUME FRACTION of " + (d.spec_id.empty() ? "no SPEC_ID" : d.spec_id);
  return d.quantity;
}

std::string ListSome(const std::vector<std::string>& items) {
  constexpr std::size_t kShown = 5;
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < kShown; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > kShown) out += ", ... (" + std::to_string(items.size() - kShown) + " more)";
  return out;
}

// Six significant digits, for notes meant for people.
std::string Short(double v) { return fmt::format("{:.6g}", v); }

std::string DeriveName(std::string_view chid) {
  std::string out;
  for (char c : chid) {
    char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out += ((l >= 'a' && l <= 'z') || (l >= '0' && l <= '9') || l == '_' || l == '-') ? l : '-';
  }
  return out;
}

// A device this close outside the box (rounding in XB and XYZ) is put on the wall, so that an
// exported bundle passes the bundle reader's exact check.
constexpr double kOnTheWall = 1e-6;

core::Vec3 ClampInto(const core::Tunnel& t, const core::Vec3& p) {
  return {std::clamp(p.x, 0.0, t.length_m), std::clamp(p.y, -t.width_m / 2, t.width_m / 2),
          std::clamp(p.z, 0.0, t.height_m)};
}

// Sensor ids allow [A-Za-z0-9_.:-]; FDS IDs may hold blanks and more.
std::string SanitiseId(std::string_view id) {
  std::string out(id);
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == ':' || c == '-')) c = '_';
  return out;
}

// Builds the experiment from the collected input: everything but the series.
class CaseBuilder {
 public:
  CaseBuilder(const FdsInput& in, const fs::path& fds_file, const FdsOptions& options, FdsCase& out)
      : in_(in), fds_file_(fds_file), options_(options), out_(out), domain_(in.domain) {
    shift_ = {domain_.lo[0], (domain_.lo[1] + domain_.hi[1]) / 2, domain_.lo[2]};
  }

  Status BuildInfo() {
    core::ExperimentInfo& info = out_.experiment.info;
    std::string chid = in_.chid;
    if (chid.empty()) {
      chid = fds_file_.stem().string();
      Note("&HEAD CHID missing: using the file name " + chid);
    }
    if (options_.name) {
      if (!IsValidExperimentName(*options_.name))
        return Status::InvalidArgument("experiment name " + Quote(*options_.name) + " must be [a-z0-9_-]+");
      info.name = *options_.name;
    } else {
      info.name = DeriveName(chid);
    }
    info.title = "FDS case " + chid;
    info.description = in_.title && !in_.title->empty() ? *in_.title : "FDS case " + chid + " (no &HEAD TITLE)";
    info.source = "FDS input " + fds_file_.filename().string();
    TS_RETURN_IF_ERROR(SetScale(info));

    if (options_.tunnel) {
      const core::Tunnel& t = *options_.tunnel;
      if (!(t.length_m > 0 && t.width_m > 0 && t.height_m > 0))
        return Status::InvalidArgument("tunnel box must have positive length, width and height");
      info.tunnel = t;
      info.tunnel.cross_section = "rectangular";
    } else {
      info.tunnel = {domain_.hi[0] - domain_.lo[0], domain_.hi[1] - domain_.lo[1], domain_.hi[2] - domain_.lo[2],
                     "rectangular"};
    }
    Note("tunnel " + Short(info.tunnel.length_m) + " x " + Short(info.tunnel.width_m) + " x " +
         Short(info.tunnel.height_m) + " m (" + (options_.tunnel ? "given" : "from &MESH") +
         "); FDS coordinates shifted: x - " + Short(shift_.x) + ", y - " + Short(shift_.y) + ", z - " +
         Short(shift_.z) + " m");

    BuildFire(info);
    BuildVentilation(info.ventilation);
    if (in_.visibility_factor) info.thresholds.visibility_factor = *in_.visibility_factor;
    if (in_.maximum_visibility) info.thresholds.max_visibility_m = *in_.maximum_visibility;
    if (in_.tmpa) info.derivation["ambient_temperature_c"] = *in_.tmpa;
    return Status::Ok();
  }

  Status SetScale(core::ExperimentInfo& info) {
    const std::string scale = options_.scale.value_or(options_.scale_factor ? "model" : "full");
    if (scale != "full" && scale != "model")
      return Status::InvalidArgument("--scale: must be 'full' or 'model', found " + Quote(scale));
    const double factor = options_.scale_factor.value_or(1.0);
    if (scale == "model" && !(factor > 1 && std::isfinite(factor)))
      return Status::InvalidArgument("--scale-factor: a model at 1:N needs N > 1 (finite), found " + Short(factor));
    if (scale == "full" && factor != 1)
      return Status::InvalidArgument("--scale-factor: must be 1 for --scale full, found " + Short(factor));
    info.scale = scale;
    info.scale_factor = factor;
    info.fire.ignition_s = 0.0;  // FDS's clock starts with the fire (T_BEGIN 0)
    if (!options_.scale && !options_.scale_factor)
      Note("FDS gives no model scale: scale set to full, scale_factor 1 (--scale model --scale-factor N for a 1:N model)");
    else
      Note("scale " + scale + ", scale_factor " + Short(factor) + " (given)");
    return Status::Ok();
  }

  core::Vec3 Shifted(const core::Vec3& p) const { return {p.x - shift_.x, p.y - shift_.y, p.z - shift_.z}; }

  void Note(std::string line) { out_.notes.push_back(std::move(line)); }

 private:
  void BuildFire(core::ExperimentInfo& info) {
    std::set<std::string> fire_surfs;
    for (const auto& [id, s] : in_.surfs)
      if (s.hrrpua || s.mlrpua) fire_surfs.insert(id);
    std::optional<Box> fire;
    double peak_kw = 0;
    bool peak_known = true;
    std::vector<std::string> used;
    for (const Patch& p : in_.patches) {
      auto it = std::find_if(p.surf_ids.begin(), p.surf_ids.end(),
                             [&](const std::string& s) { return fire_surfs.contains(s); });
      if (it == p.surf_ids.end()) continue;
      used.push_back("&" + p.group + " line " + std::to_string(p.line) + " (SURF " + *it + ")");
      if (fire)
        fire->Grow(p.box);
      else
        fire = p.box;
      const Surf& s = in_.surfs.at(*it);
      if (s.hrrpua)
        peak_kw += *s.hrrpua * BurningArea(p);
      else
        peak_known = false;
    }
    const core::Tunnel& t = info.tunnel;
    if (fire) {
      Box b = *fire;
      for (int a = 0; a < 3; ++a) Thicken(b, a);
      core::Vec3 lo = Shifted({b.lo[0], b.lo[1], b.lo[2]});
      core::Vec3 hi = Shifted({b.hi[0], b.hi[1], b.hi[2]});
      // Keep the box inside the tunnel (a given --tunnel may be smaller than the domain).
      lo = ClampInto(t, lo);
      hi = ClampInto(t, hi);
      if (hi.x > lo.x && hi.y > lo.y && hi.z > lo.z) {
        info.fire.base_centre = {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, lo.z};
        info.fire.size_m = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
        if (peak_known && peak_kw > 0) info.fire.peak_hrr_kw = peak_kw;
        Note("fire box from " + ListSome(used) +
             (info.fire.peak_hrr_kw ? ", peak " + Short(peak_kw) + " kW (HRRPUA x burning area)"
                                    : ", peak HRR unknown (MLRPUA)"));
        return;
      }
      Note("the burning &VENT/&OBST lies outside the tunnel box");
    }
    info.fire.size_m = {std::min(1.0, t.length_m), std::min(1.0, t.width_m), std::min(1.0, t.height_m)};
    info.fire.base_centre = {t.length_m / 2, 0.0, 0.0};
    Note("no &VENT or &OBST uses a SURF with HRRPUA or MLRPUA: fire box put at the tunnel centre, 1 m across");
  }

  // A burner vent is a plane; give it the thickness of a grid cell so the fire box has a volume.
  void Thicken(Box& b, int axis) const {
    if (b.hi[axis] > b.lo[axis]) return;
    double cell = 0;
    for (const Mesh& m : in_.meshes) cell = std::max(cell, m.cell[axis]);
    if (cell <= 0) cell = 0.01 * (domain_.hi[axis] - domain_.lo[axis]);
    if (axis == 2) {  // upward from a floor burner, downward from a ceiling one
      if (b.lo[2] + cell <= domain_.hi[2])
        b.hi[2] = b.lo[2] + cell;
      else
        b.lo[2] = b.hi[2] - cell;
    } else {
      b.lo[axis] -= cell / 2;
      b.hi[axis] += cell / 2;
    }
  }

  static double BurningArea(const Patch& p) {
    std::array<double, 3> e{};
    for (int a = 0; a < 3; ++a) e[a] = p.box.hi[a] - p.box.lo[a];
    if (p.group == "OBST") return e[0] * e[1];  // the top face
    if (e[0] == 0) return e[1] * e[2];
    if (e[1] == 0) return e[0] * e[2];
    return e[0] * e[1];
  }

  void BuildVentilation(core::Ventilation& v) {
    // A supply (VEL < 0 blows into the domain) or exhaust on an end face drives the flow along x.
    for (int end = 0; end < 2; ++end) {
      for (const Patch& p : in_.patches) {
        if (p.group != "VENT") continue;
        double face = end == 0 ? domain_.lo[0] : domain_.hi[0];
        if (!(p.box.lo[0] == face && p.box.hi[0] == face)) continue;
        for (const std::string& id : p.surf_ids) {
          auto it = in_.surfs.find(id);
          if (it == in_.surfs.end() || !it->second.vel || *it->second.vel == 0) continue;
          double vel = *it->second.vel;
          double u = end == 0 ? -vel : vel;
          v.kind = "longitudinal";
          v.velocity_m_s = u;
          v.direction = u >= 0 ? "+x" : "-x";
          Note("ventilation: longitudinal, " + Short(u) + " m/s from SURF " + id + " VEL=" + Short(vel) + " on the " +
               (end == 0 ? "x-min" : "x-max") + " face (&VENT line " + std::to_string(p.line) + ")");
          return;
        }
      }
    }
    v.kind = "natural";
    v.velocity_m_s.reset();
    v.direction = "+x";
    Note("ventilation: natural (no &VENT on an end face uses a SURF with VEL)");
  }

  const FdsInput& in_;
  const fs::path& fds_file_;
  const FdsOptions& options_;
  FdsCase& out_;
  const Box& domain_;
  core::Vec3 shift_;
};

}  // namespace

Result<FdsCase> ReadFds(const fs::path& fds_file, const fs::path& devc_csv, const FdsOptions& options) {
  Result<std::string> text = ReadTextFile(fds_file);
  if (!text.ok()) return text.status();
  Result<std::vector<NamelistRecord>> records = ParseNamelists(*text, fds_file);
  if (!records.ok()) return records.status();
  Result<FdsInput> input = fds::CollectFdsInput(*records, fds_file);
  if (!input.ok()) return input.status();

  FdsCase out;
  CaseBuilder builder(*input, fds_file, options, out);
  TS_RETURN_IF_ERROR(builder.BuildInfo());
  for (const std::string& n : input->device_notes) builder.Note(n);

  // Which devices become sensors, in the order of the input file.
  std::vector<std::pair<const Device*, Mapping>> mapped;
  std::map<std::string, int> skipped;
  std::set<std::string> wanted;
  for (const Device& d : input->devices) {
    std::optional<Mapping> m = MapQuantity(d);
    if (!m) {
      ++skipped[SkippedLabel(d)];
      continue;
    }
    if (!wanted.insert(d.id).second)
      return ErrorAt(fds_file, d.line, "&DEVC ID: " + Quote(d.id) + " is used by two devices");
    mapped.emplace_back(&d, *m);
  }
  for (const auto& [label, count] : skipped)
    builder.Note("skipped " + std::to_string(count) + " " + label + " device" + (count == 1 ? "" : "s"));

  Result<DevcTable> table = ReadDevcCsv(devc_csv, wanted);
  if (!table.ok()) return table.status();
  std::map<std::string_view, std::size_t> column_of;
  for (std::size_t c = 0; c < table->ids.size(); ++c) column_of.emplace(table->ids[c], c);

  const core::Tunnel& tunnel = out.experiment.info.tunnel;
  std::vector<std::string> no_column, bad_unit, outside, renamed;
  std::set<std::string> ids;
  bool cross_components = false;
  for (const auto& [d, m] : mapped) {
    auto it = column_of.find(d->id);
    if (it == column_of.end()) {
      no_column.push_back(d->id);
      continue;
    }
    const std::size_t c = it->second;
    std::optional<double> factor = UnitFactor(m.quantity, table->units[c]);
    if (!factor) {
      bad_unit.push_back(d->id + " (" + table->units[c] + ")");
      continue;
    }
    core::Sensor s;
    s.id = SanitiseId(d->id);
    if (s.id != d->id) renamed.push_back(d->id + " -> " + s.id);
    if (!ids.insert(s.id).second)
      return ErrorAt(fds_file, d->line,
                     "&DEVC ID: " + Quote(d->id) + " becomes sensor " + s.id + ", which another device already is");
    s.kind = m.kind;
    s.quantity = m.quantity;
    s.position = builder.Shifted(d->xyz);
    if (!tunnel.Contains(s.position, kOnTheWall)) {
      outside.push_back(d->id);
      continue;
    }
    s.position = ClampInto(tunnel, s.position);
    cross_components = cross_components || d->quantity == "V-VELOCITY" || d->quantity == "W-VELOCITY";
    s.series.times_s = table->times_s;
    s.series.values.reserve(table->times_s.size());
    for (std::size_t r = 0; r < table->values[c].size(); ++r) {
      const double v = table->values[c][r];
      const float stored = static_cast<float>(v * *factor);
      // A finite double beyond float32 (or pushed there by the unit factor) would be stored as
      // infinity, which no bundle can spell: refuse it as the bundle reader does.
      if (std::isinf(stored))
        return ErrorAt(devc_csv, table->lines[r],
                       "column " + d->id + ": " + FormatDouble(v) + " " + table->units[c] +
                           " is out of the float32 range once converted");
      s.series.values.push_back(stored);
    }
    out.experiment.sensors.push_back(std::move(s));
  }

  const std::string devc_name = devc_csv.filename().string();
  if (!no_column.empty())
    builder.Note(std::to_string(no_column.size()) + " device(s) have no column in " + devc_name + ": " +
                 ListSome(no_column));
  if (!bad_unit.empty())
    builder.Note(std::to_string(bad_unit.size()) +
                 " device(s) skipped for a unit with no known conversion: " + ListSome(bad_unit));
  if (!outside.empty())
    builder.Note(std::to_string(outside.size()) + " device(s) outside the tunnel box skipped: " + ListSome(outside));
  if (!renamed.empty())
    builder.Note(std::to_string(renamed.size()) + " device ID(s) renamed to fit [A-Za-z0-9_.:-]: " + ListSome(renamed));
  if (cross_components) builder.Note("V-VELOCITY and W-VELOCITY devices are stored as velocity (cross and vertical)");

  std::set<std::string_view> devc_ids;
  for (const Device& d : input->devices) devc_ids.insert(d.id);
  std::vector<std::string> orphan_columns;
  for (const std::string& id : table->ids)
    if (!devc_ids.contains(id)) orphan_columns.push_back(id);
  if (!orphan_columns.empty())
    builder.Note(std::to_string(orphan_columns.size()) + " column(s) of " + devc_name + " have no &DEVC in " +
                 fds_file.filename().string() + ": " + ListSome(orphan_columns));

  std::map<std::string, int> per_kind;
  for (const core::Sensor& s : out.experiment.sensors) ++per_kind[std::string(core::KindName(s.kind))];
  std::string summary = "imported " + std::to_string(out.experiment.sensors.size()) + " sensors";
  for (const auto& [kind, n] : per_kind) summary += ", " + std::to_string(n) + " " + kind;
  if (!table->times_s.empty())
    summary += "; " + std::to_string(table->times_s.size()) + " times, " + Short(table->times_s.front()) + " to " +
               Short(table->times_s.back()) + " s";
  builder.Note(summary);
  return out;
}

}  // namespace ts::import
