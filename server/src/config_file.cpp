#include "ts/server/config_file.h"

#include <toml++/toml.h>

#include <algorithm>
#include <sstream>

namespace ts::server {
namespace {

Status Refused(const std::filesystem::path& file, int line, std::string_view key, const std::string& why) {
  return Status::InvalidArgument(file.string() + ":" + std::to_string(line) + ": " + std::string(key) + ": " + why);
}

}  // namespace

Result<std::vector<ConfigSetting>> ReadConfigFile(const std::filesystem::path& file) {
  toml::table table;
  try {
    table = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    const auto line = static_cast<int>(e.source().begin.line);
    if (line == 0) return Status::InvalidArgument(file.string() + ": " + std::string(e.description()));
    return Status::InvalidArgument(file.string() + ":" + std::to_string(line) + ": " + std::string(e.description()));
  }
  std::vector<ConfigSetting> out;
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    const int line = static_cast<int>(node.source().begin.line);
    if (name == "config" || name == "help") return Refused(file, line, name, "not a setting of the config file");
    ConfigSetting setting{"--" + name, {}, line};
    if (const auto* text = node.as_string()) {
      setting.value.push_back(text->get());
    } else if (const auto* number = node.as_integer()) {
      setting.value.push_back(std::to_string(number->get()));
    } else if (const auto* flag = node.as_boolean()) {
      if (!flag->get()) continue;
    } else if (node.is_table()) {
      return Refused(file, line, name,
                     "tables are not settings: every key is a command-line option without its dashes, at the top");
    } else {
      std::ostringstream type;
      type << node.type();
      return Refused(file, line, name,
                     "a value of type " + type.str() + " is not a setting's value (a string, integer or boolean)");
    }
    out.push_back(std::move(setting));
  }
  // toml++ keeps keys sorted; the file's order makes errors and overrides read as written.
  std::stable_sort(out.begin(), out.end(),
                   [](const ConfigSetting& a, const ConfigSetting& b) { return a.line < b.line; });
  return out;
}

}  // namespace ts::server
