#include "stream_support.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ts::testing {

client::SceneSpec Volume(std::vector<std::string> fields, int nx, int ny, int nz, client::Encoding encoding) {
  client::SceneSpec spec;
  spec.experiment = kSample;
  spec.fields = std::move(fields);
  spec.nx = nx;
  spec.ny = ny;
  spec.nz = nz;
  spec.encoding = encoding;
  return spec;
}

client::SceneSpec Section(std::vector<std::string> fields, double x_m, int ny, int nz, client::Encoding encoding) {
  client::SceneSpec spec = Volume(std::move(fields), 1, ny, nz, encoding);
  spec.plane = client::SceneSpec::Plane{client::Axis::kX, x_m};
  return spec;
}

std::unique_ptr<client::SceneClient> ConnectScenes(std::uint16_t port, std::string* error,
                                                   client::SceneClientOptions options) {
  auto c = client::SceneClient::Connect("127.0.0.1", port, std::move(options));
  if (!c.ok()) {
    *error = c.status().ToString();
    return nullptr;
  }
  return std::move(c).value();
}

std::vector<client::Keyframe> KeyframesUntil(client::SceneClient& c, std::uint32_t scene,
                                             const std::function<bool(const std::vector<client::Keyframe>&)>& enough,
                                             std::chrono::milliseconds timeout) {
  std::vector<client::Keyframe> got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!enough(got)) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    auto k = c.NextKeyframe(left);
    if (!k) break;
    if (k->scene_id == scene) got.push_back(std::move(*k));
  }
  return got;
}

std::optional<client::Keyframe> WaitForKeyframe(client::SceneClient& c, std::uint32_t scene, std::uint32_t index,
                                                std::chrono::milliseconds timeout,
                                                std::optional<std::uint64_t> spec_version) {
  auto got = KeyframesUntil(
      c, scene,
      [&](const std::vector<client::Keyframe>& ks) {
        return !ks.empty() && ks.back().index == index && (!spec_version || ks.back().spec_version == *spec_version);
      },
      timeout);
  if (got.empty() || got.back().index != index) return std::nullopt;
  if (spec_version && got.back().spec_version != *spec_version) return std::nullopt;
  return got.back();
}

namespace v1 = ::tunnelsight::v1;

v1::Envelope OpenRequest(std::uint64_t id, const v1::SceneSpec& spec, double time_s) {
  v1::Envelope e;
  e.set_request_id(id);
  *e.mutable_open_scene_request()->mutable_spec() = spec;
  e.mutable_open_scene_request()->set_time_s(time_s);
  return e;
}

v1::SceneSpec WireVolume(int nx, int ny, int nz) {
  v1::SceneSpec spec;
  spec.set_experiment(kSample);
  spec.add_fields("temperature");
  spec.set_nx(nx);
  spec.set_ny(ny);
  spec.set_nz(nz);
  return spec;
}

v1::Envelope SeekRequest(std::uint64_t id, std::uint32_t scene, double t) {
  v1::Envelope e;
  e.set_request_id(id);
  e.mutable_playback_request()->set_scene_id(scene);
  e.mutable_playback_request()->set_seek_s(t);
  return e;
}

std::size_t ResidentBytes(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      std::size_t kib = 0;
      fields >> kib;
      return kib * 1024;
    }
  }
  return 0;
}

int ChildPid(const std::string& name) {
  const int self = static_cast<int>(::getpid());
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string pid = entry.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string content((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    // pid (comm) state ppid ...: comm may hold spaces, so read from the last ')'.
    const auto open = content.find('(');
    const auto close = content.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string comm = content.substr(open + 1, close - open - 1);
    std::istringstream rest(content.substr(close + 1));
    std::string state;
    int ppid = 0;
    rest >> state >> ppid;
    if (ppid == self && comm == name.substr(0, 15)) return std::stoi(pid);
  }
  return 0;
}

}  // namespace ts::testing
