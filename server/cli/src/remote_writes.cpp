#include "remote_writes.h"

#include <filesystem>

#include "write_output.h"

namespace ts::cli {
namespace {

namespace fs = std::filesystem;

store::ExperimentSummary ToSummary(const client::ExperimentEntry& e) {
  return {e.name, e.title, e.scale, e.sensor_count, e.start_time_s, e.end_time_s, e.imported_at_unix_s};
}

// The name a bundle folder goes by in the progress line: its last part ("memorial-615b").
std::string BundleName(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  const std::string name = p.filename().string();
  return name.empty() || name == "." ? dir : name;
}

Status Import(const Arguments& args, ClientSource& source, std::ostream& out, std::ostream& err, bool terminal) {
  auto c = source.Connection();
  if (!c.ok()) return c.status();
  ProgressLine progress(BundleName(args.positional.at(0)), err, terminal);
  auto id = (*c)->UploadBundle(args.positional.at(0),
                               [&](std::uint64_t sent, std::uint64_t total) { progress.Update(sent, total); });
  progress.Finish();
  if (!id.ok()) return source.Failure(id.status());
  auto imported = (*c)->Import(*id, args.flags.count("replace") > 0);
  if (!imported.ok()) return source.Failure(imported.status());
  PrintImported(ToSummary(imported->experiment), imported->notes, "on " + source.server().text,
                args.flags.count("json") > 0, out);
  return Status::Ok();
}

Status Delete(const Arguments& args, ClientSource& source, std::ostream& out) {
  auto c = source.Connection();
  if (!c.ok()) return c.status();
  if (Status s = (*c)->Delete(args.positional.at(0)); !s.ok()) return source.Failure(s);
  PrintDeleted(args.positional.at(0), args.flags.count("json") > 0, out);
  return Status::Ok();
}

}  // namespace

Status RunRemoteWrite(const Arguments& args, ClientSource& source, std::ostream& out, std::ostream& err,
                      bool terminal) {
  return args.command == "import" ? Import(args, source, out, err, terminal) : Delete(args, source, out);
}

}  // namespace ts::cli
