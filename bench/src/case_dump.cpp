#include "case_dump.h"

#include <cmath>
#include <limits>
#include <system_error>
#include <vector>

#include "table.h"

namespace ts::bench {

CaseDump::CaseDump(std::filesystem::path dir) : dir_(std::move(dir)), manifest_(dir_ / "manifest.csv") {}

Result<CaseDump> CaseDump::Create(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::IoError(dir.string() + ": " + ec.message());
  CaseDump dump(dir);
  dump.manifest_ << "dataset,case,grid_label,time_s,scored,sensors_file,targets_file,n_sensors,n_targets\n";
  if (!dump.manifest_) return Status::IoError((dir / "manifest.csv").string() + ": cannot write");
  return dump;
}

Status CaseDump::Add(const CaseInfo& info, std::span<const core::PointSample> sensors,
                     std::span<const core::Vec3> targets, std::span<const double> truth) {
  const std::string stem = info.dataset + "-" + info.name + "-" + info.grid_label;
  const auto sensors_file = dir_ / (stem + "-sensors.csv");
  const auto targets_file = dir_ / (stem + "-targets.f64");
  {
    std::ofstream s(sensors_file);
    s << "x_m,y_m,z_m,value\n";
    for (const auto& p : sensors)
      s << Num(p.position.x) << ',' << Num(p.position.y) << ',' << Num(p.position.z) << ',' << Num(p.value) << '\n';
    if (!s) return Status::IoError(sensors_file.string() + ": cannot write");
  }
  {
    std::vector<double> buf;
    buf.reserve(targets.size() * 4);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      buf.insert(buf.end(), {targets[i].x, targets[i].y, targets[i].z,
                             truth.empty() ? std::numeric_limits<double>::quiet_NaN() : truth[i]});
    }
    std::ofstream t(targets_file, std::ios::binary);
    t.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(double)));
    if (!t) return Status::IoError(targets_file.string() + ": cannot write");
  }
  manifest_ << info.dataset << ',' << info.name << ',' << info.grid_label << ',' << Num(info.time_s) << ','
            << (info.scored ? 1 : 0) << ',' << sensors_file.filename().string() << ','
            << targets_file.filename().string() << ',' << sensors.size() << ',' << targets.size() << '\n';
  manifest_.flush();
  if (!manifest_) return Status::IoError((dir_ / "manifest.csv").string() + ": cannot write");
  return Status::Ok();
}

}  // namespace ts::bench
