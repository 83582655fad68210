#include "live_bundle.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "live_csv.h"

namespace ts::cli {
namespace {

namespace fs = std::filesystem;

std::string_view TrimLeft(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  return text;
}

// Whether `line` is the key `name` of the table it is in: "name = ...", "name=...".
bool IsNameKey(std::string_view line) {
  line = TrimLeft(line);
  if (!line.starts_with("name")) return false;
  line = TrimLeft(line.substr(4));
  return line.starts_with("=");
}

std::string TomlString(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

Result<std::string> ReadText(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Status::NotFound(path.string() + ": file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Status::IoError(path.string() + ": cannot read");
  return text.str();
}

std::string RenamedToml(std::string_view toml, std::string_view name) {
  const std::string line_for_name = "name = " + TomlString(name);
  std::string out;
  std::size_t pos = 0;
  bool replaced = false, in_table = false;
  while (pos < toml.size()) {
    const std::size_t end = toml.find('\n', pos);
    const std::size_t stop = end == std::string_view::npos ? toml.size() : end;
    const std::string_view line = toml.substr(pos, stop - pos);
    if (TrimLeft(line).starts_with("[")) in_table = true;
    if (!in_table && !replaced && IsNameKey(line)) {
      out += line_for_name;
      replaced = true;
    } else {
      out += line;
    }
    if (end != std::string_view::npos) out += '\n';
    pos = stop + 1;
  }
  return replaced ? out : line_for_name + "\n" + out;
}

Result<client::CreateLiveRequest> LiveRequestFromBundle(const fs::path& dir, const std::optional<std::string>& name,
                                                        double late_window_s) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Status::NotFound(dir.string() + ": bundle folder not found");
  client::CreateLiveRequest request;
  auto toml = ReadText(dir / "experiment.toml");
  if (!toml.ok()) return toml.status();
  request.experiment_toml = name ? RenamedToml(*toml, *name) : std::move(toml).value();
  auto sensors = ReadText(dir / "sensors.csv");
  if (!sensors.ok()) return sensors.status();
  request.sensors_csv = std::move(sensors).value();
  request.late_window_s = late_window_s;
  const fs::path signals = dir / "signals.csv";
  if (fs::exists(signals, ec)) {
    std::ifstream in(signals, std::ios::binary);
    std::string header;
    if (!std::getline(in, header)) return Status::InvalidArgument(signals.string() + ":1: the file has no header");
    auto reader = TableReader::FromHeader(signals.string(), header);
    if (!reader.ok()) return reader.status();
    request.signals = reader->columns();
  }
  return request;
}

}  // namespace ts::cli
