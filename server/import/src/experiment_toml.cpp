#include "experiment_toml.h"

#include <toml++/toml.h>

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <iterator>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "numbers.h"
#include "text_file.h"

namespace ts::import {
namespace {

// toml++'s descriptions may quote the offending text raw, newline included ("saw 'tru\n'"): an
// error message stays one line, its control characters escaped.
std::string OneLine(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      fmt::format_to(std::back_inserter(out), "\\x{:02x}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

// Reads one experiment.toml; every method returns the first broken rule as a Status.
class InfoReader {
 public:
  explicit InfoReader(std::filesystem::path path) : path_(std::move(path)) {}

  Result<core::ExperimentInfo> Read(const toml::table& root) {
    core::ExperimentInfo info;
    TS_RETURN_IF_ERROR(ReadHeader(root, info));
    const toml::table* tunnel = nullptr;
    TS_RETURN_IF_ERROR(RequireTable(root, "tunnel", tunnel));
    TS_RETURN_IF_ERROR(ReadTunnel(*tunnel, info.tunnel));
    const toml::table* fire = nullptr;
    TS_RETURN_IF_ERROR(RequireTable(root, "fire", fire));
    TS_RETURN_IF_ERROR(ReadFire(*fire, info.tunnel, info.fire));
    const toml::table* ventilation = nullptr;
    TS_RETURN_IF_ERROR(RequireTable(root, "ventilation", ventilation));
    TS_RETURN_IF_ERROR(ReadVentilation(*ventilation, info.ventilation));
    TS_RETURN_IF_ERROR(ReadOptionalTables(root, info));
    return info;
  }

 private:
  static std::size_t LineOf(const toml::node& node) {
    return node.source().begin.line > 0 ? node.source().begin.line : 1;
  }

  static std::string Field(std::string_view table, std::string_view key) {
    if (table.empty()) return std::string(key);
    return "[" + std::string(table) + "] " + std::string(key);
  }

  Status Error(const toml::node& at, std::string_view table, std::string_view key, std::string_view what) const {
    return ErrorAt(path_, LineOf(at), Field(table, key) + ": " + std::string(what));
  }

  // `out` is null when the key is absent and `required` is false.
  Status Lookup(const toml::table& t, std::string_view table, std::string_view key, bool required,
                const toml::node*& out) const {
    out = t.get(key);
    if (out == nullptr && required) return Error(t, table, key, "required key missing");
    return Status::Ok();
  }

  Status GetString(const toml::table& t, std::string_view table, std::string_view key, bool required,
                   std::optional<std::string>& out) const {
    const toml::node* node = nullptr;
    TS_RETURN_IF_ERROR(Lookup(t, table, key, required, node));
    if (node == nullptr) return Status::Ok();
    if (!node->is_string()) return Error(*node, table, key, "must be a string");
    out = node->as_string()->get();
    return Status::Ok();
  }

  Status GetNumber(const toml::table& t, std::string_view table, std::string_view key, bool required,
                   std::optional<double>& out) const {
    const toml::node* node = nullptr;
    TS_RETURN_IF_ERROR(Lookup(t, table, key, required, node));
    if (node == nullptr) return Status::Ok();
    return NumberOf(*node, table, key, out);
  }

  Status NumberOf(const toml::node& node, std::string_view table, std::string_view key,
                  std::optional<double>& out) const {
    std::optional<double> v = node.is_number() ? node.value<double>() : std::nullopt;
    if (!v || !std::isfinite(*v)) return Error(node, table, key, "must be a finite number");
    out = v;
    return Status::Ok();
  }

  Status RequireTable(const toml::table& root, std::string_view key, const toml::table*& out) const {
    const toml::node* node = root.get(key);
    if (node == nullptr) return ErrorAt(path_, 1, "[" + std::string(key) + "]: required table missing");
    if (!node->is_table()) return Error(*node, "", key, "must be a table");
    out = node->as_table();
    return Status::Ok();
  }

  Status ReadHeader(const toml::table& root, core::ExperimentInfo& info) const {
    std::optional<std::string> s;
    TS_RETURN_IF_ERROR(GetString(root, "", "format", true, s));
    if (*s != kBundleFormat)
      return Error(*root.get("format"), "", "format",
                   "must be '" + std::string(kBundleFormat) + "', found " + Quote(*s));
    TS_RETURN_IF_ERROR(GetString(root, "", "name", true, s));
    if (!IsValidExperimentName(*s))
      return Error(*root.get("name"), "", "name", Quote(*s) + " must be lower case letters, digits, '-' or '_'");
    info.name = *s;
    for (auto [key, field] : {std::pair{"title", &info.title}, std::pair{"description", &info.description},
                              std::pair{"source", &info.source}}) {
      TS_RETURN_IF_ERROR(GetString(root, "", key, true, s));
      if (Trim(*s).empty()) return Error(*root.get(key), "", key, "must be a non-empty string");
      *field = *s;
    }
    TS_RETURN_IF_ERROR(GetString(root, "", "scale", true, s));
    if (*s != "full" && *s != "model")
      return Error(*root.get("scale"), "", "scale", "must be 'full' or 'model', found " + Quote(*s));
    info.scale = *s;
    std::optional<double> d;
    TS_RETURN_IF_ERROR(GetNumber(root, "", "scale_factor", true, d));
    if (*d <= 0) return Error(*root.get("scale_factor"), "", "scale_factor", "must be positive");
    info.scale_factor = *d;
    return Status::Ok();
  }

  Status ReadTunnel(const toml::table& t, core::Tunnel& tunnel) const {
    for (auto [key, field] : {std::pair{"length_m", &tunnel.length_m}, std::pair{"width_m", &tunnel.width_m},
                              std::pair{"height_m", &tunnel.height_m}}) {
      std::optional<double> d;
      TS_RETURN_IF_ERROR(GetNumber(t, "tunnel", key, true, d));
      if (*d <= 0) return Error(*t.get(key), "tunnel", key, "must be positive");
      *field = *d;
    }
    std::optional<std::string> s;
    TS_RETURN_IF_ERROR(GetString(t, "tunnel", "cross_section", true, s));
    if (*s != "rectangular")
      return Error(*t.get("cross_section"), "tunnel", "cross_section",
                   "must be 'rectangular' (the only one in version 1), found " + Quote(*s));
    tunnel.cross_section = *s;
    return Status::Ok();
  }

  Status ReadFire(const toml::table& t, const core::Tunnel& tunnel, core::FireSource& fire) const {
    for (auto [key, field] : {std::pair{"x_m", &fire.base_centre.x}, std::pair{"y_m", &fire.base_centre.y},
                              std::pair{"z_m", &fire.base_centre.z}}) {
      std::optional<double> d;
      TS_RETURN_IF_ERROR(GetNumber(t, "fire", key, true, d));
      *field = *d;
    }
    const toml::node* size = nullptr;
    TS_RETURN_IF_ERROR(Lookup(t, "fire", "size_m", true, size));
    const toml::array* a = size->as_array();
    if (a == nullptr || a->size() != 3) return Error(*size, "fire", "size_m", "must be an array of 3 positive numbers");
    double* dims[3] = {&fire.size_m.x, &fire.size_m.y, &fire.size_m.z};
    for (std::size_t i = 0; i < 3; ++i) {
      std::optional<double> v = (*a)[i].is_number() ? (*a)[i].value<double>() : std::nullopt;
      if (!v || !std::isfinite(*v) || *v <= 0)
        return Error(*size, "fire", "size_m", "must be an array of 3 positive numbers");
      *dims[i] = *v;
    }
    std::optional<double> peak;
    TS_RETURN_IF_ERROR(GetNumber(t, "fire", "peak_hrr_kw", false, peak));
    if (peak && *peak <= 0) return Error(*t.get("peak_hrr_kw"), "fire", "peak_hrr_kw", "must be positive");
    fire.peak_hrr_kw = peak;
    // Any finite experiment time: a logger may start after the fire is lit, or long before.
    TS_RETURN_IF_ERROR(GetNumber(t, "fire", "ignition_s", false, fire.ignition_s));

    constexpr double kEps = 1e-9;
    const core::Vec3& c = fire.base_centre;
    const core::Vec3& s = fire.size_m;
    if (c.x - s.x / 2 < -kEps || c.x + s.x / 2 > tunnel.length_m + kEps || c.y - s.y / 2 < -tunnel.width_m / 2 - kEps ||
        c.y + s.y / 2 > tunnel.width_m / 2 + kEps || c.z < -kEps || c.z + s.z > tunnel.height_m + kEps) {
      return Error(t, "fire", "x_m/y_m/z_m/size_m",
                   fmt::format("box (centre of base {:g},{:g},{:g}, size {:g} x {:g} x {:g} m) is not inside the "
                               "tunnel",
                               c.x, c.y, c.z, s.x, s.y, s.z));
    }
    return Status::Ok();
  }

  Status ReadVentilation(const toml::table& t, core::Ventilation& v) const {
    std::optional<std::string> kind;
    TS_RETURN_IF_ERROR(GetString(t, "ventilation", "kind", true, kind));
    if (*kind != "longitudinal" && *kind != "transverse" && *kind != "natural" && *kind != "none")
      return Error(*t.get("kind"), "ventilation", "kind",
                   "must be longitudinal, transverse, natural or none, found " + Quote(*kind));
    v.kind = *kind;
    std::optional<double> velocity;
    TS_RETURN_IF_ERROR(GetNumber(t, "ventilation", "velocity_m_s", false, velocity));
    v.velocity_m_s = velocity;
    std::optional<std::string> direction;
    TS_RETURN_IF_ERROR(GetString(t, "ventilation", "direction", false, direction));
    if (!direction) {
      // Absent: the velocity's sign says it, else the default.
      v.direction = (velocity && *velocity < 0) ? "-x" : "+x";
      return Status::Ok();
    }
    if (*direction != "+x" && *direction != "-x")
      return Error(*t.get("direction"), "ventilation", "direction", "must be '+x' or '-x', found " + Quote(*direction));
    v.direction = *direction;
    if (velocity && *velocity != 0 && ((*velocity > 0) != (*direction == "+x"))) {
      return Error(*t.get("velocity_m_s"), "ventilation", "velocity_m_s",
                   FormatDouble(*velocity) + " disagrees with direction " + *direction + " (+ means towards +x)");
    }
    return Status::Ok();
  }

  Status ReadOptionalTables(const toml::table& root, core::ExperimentInfo& info) const {
    if (const toml::node* node = root.get("thresholds")) {
      if (!node->is_table()) return Error(*node, "", "thresholds", "must be a table");
      const toml::table& t = *node->as_table();
      for (auto [key, field, positive] : {std::tuple{"fire_temperature_c", &info.thresholds.fire_temperature_c, false},
                                          std::tuple{"visibility_factor", &info.thresholds.visibility_factor, true},
                                          std::tuple{"max_visibility_m", &info.thresholds.max_visibility_m, true}}) {
        std::optional<double> d;
        TS_RETURN_IF_ERROR(GetNumber(t, "thresholds", key, false, d));
        if (!d) continue;
        if (positive && *d <= 0) return Error(*t.get(key), "thresholds", key, "must be positive");
        *field = *d;
      }
    }
    if (const toml::node* node = root.get("ranges")) {
      if (!node->is_table()) return Error(*node, "", "ranges", "must be a table");
      for (auto&& [key, value] : *node->as_table()) {
        const toml::array* a = value.as_array();
        std::optional<double> lo, hi;
        if (a != nullptr && a->size() == 2 && (*a)[0].is_number() && (*a)[1].is_number()) {
          lo = (*a)[0].value<double>();
          hi = (*a)[1].value<double>();
        }
        if (!lo || !hi || !std::isfinite(*lo) || !std::isfinite(*hi) || !(*lo < *hi))
          return Error(value, "ranges", key.str(), "must be [min, max] with min < max");
        info.ranges[std::string(key.str())] = core::Range{*lo, *hi};
      }
    }
    if (const toml::node* node = root.get("derivation")) {
      if (!node->is_table()) return Error(*node, "", "derivation", "must be a table");
      for (auto&& [key, value] : *node->as_table()) {
        std::optional<double> d;
        TS_RETURN_IF_ERROR(NumberOf(value, "derivation", key.str(), d));
        info.derivation[std::string(key.str())] = *d;
      }
    }
    return Status::Ok();
  }

  std::filesystem::path path_;
};

// A TOML basic string: quotes, backslashes and control characters escaped, by toml++'s own writer
// (UTF-8 kept as it is; a byte that is not UTF-8 written as \u00XX).
std::string TomlString(std::string_view s) {
  std::ostringstream out;
  out << toml::toml_formatter{toml::value<std::string>{std::string(s)}, toml::format_flags::allow_unicode_strings};
  return std::move(out).str();
}

std::string TomlKey(std::string_view key) {
  bool bare = !key.empty();
  for (char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) bare = false;
  return bare ? std::string(key) : TomlString(key);
}

// Shortest round-trip double, always with a '.' or exponent so TOML reads it as a float.
std::string TomlFloat(double v) {
  std::string s = FormatDouble(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n' covers nan and inf
  return s;
}

}  // namespace

bool IsValidExperimentName(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_')) return false;
  return true;
}

Result<core::ExperimentInfo> ReadExperimentToml(const std::filesystem::path& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  try {
    toml::table root = toml::parse(*text, path.string());
    return InfoReader(path).Read(root);
  } catch (const toml::parse_error& e) {
    return ErrorAt(path, e.source().begin.line, "TOML syntax: " + OneLine(e.description()));
  } catch (const std::exception& e) {
    return Status::Internal(path.string() + ": " + e.what());
  }
}

std::string FormatExperimentToml(const core::ExperimentInfo& info) {
  std::string out;
  auto line = [&out](std::string_view key, const std::string& value) {
    out += key;
    out += " = ";
    out += value;
    out += '\n';
  };
  line("format", TomlString(kBundleFormat));
  line("name", TomlString(info.name));
  line("title", TomlString(info.title));
  line("description", TomlString(info.description));
  line("source", TomlString(info.source));
  line("scale", TomlString(info.scale));
  line("scale_factor", TomlFloat(info.scale_factor));

  out += "\n[tunnel]\n";
  line("length_m", TomlFloat(info.tunnel.length_m));
  line("width_m", TomlFloat(info.tunnel.width_m));
  line("height_m", TomlFloat(info.tunnel.height_m));
  line("cross_section", TomlString(info.tunnel.cross_section));

  out += "\n[fire]\n";
  line("x_m", TomlFloat(info.fire.base_centre.x));
  line("y_m", TomlFloat(info.fire.base_centre.y));
  line("z_m", TomlFloat(info.fire.base_centre.z));
  line("size_m", "[" + TomlFloat(info.fire.size_m.x) + ", " + TomlFloat(info.fire.size_m.y) + ", " +
                     TomlFloat(info.fire.size_m.z) + "]");
  if (info.fire.peak_hrr_kw) line("peak_hrr_kw", TomlFloat(*info.fire.peak_hrr_kw));
  if (info.fire.ignition_s) line("ignition_s", TomlFloat(*info.fire.ignition_s));

  out += "\n[ventilation]\n";
  line("kind", TomlString(info.ventilation.kind));
  if (info.ventilation.velocity_m_s) line("velocity_m_s", TomlFloat(*info.ventilation.velocity_m_s));
  line("direction", TomlString(info.ventilation.direction));

  out += "\n[thresholds]\n";
  line("fire_temperature_c", TomlFloat(info.thresholds.fire_temperature_c));
  line("visibility_factor", TomlFloat(info.thresholds.visibility_factor));
  line("max_visibility_m", TomlFloat(info.thresholds.max_visibility_m));

  if (!info.ranges.empty()) {
    out += "\n[ranges]\n";
    for (const auto& [key, r] : info.ranges) line(TomlKey(key), "[" + TomlFloat(r.min) + ", " + TomlFloat(r.max) + "]");
  }
  if (!info.derivation.empty()) {
    out += "\n[derivation]\n";
    for (const auto& [key, v] : info.derivation) line(TomlKey(key), TomlFloat(v));
  }
  return out;
}

}  // namespace ts::import
