#include "live_commands.h"

#include "live_bundle.h"
#include "live_feeders.h"
#include "live_link.h"
#include "text_format.h"

namespace ts::cli {
namespace {

Status LiveCreate(const Arguments& args, LiveLink& link, std::ostream& out) {
  auto late = NumberOption(args, "late-window", 0, 3600, 0);
  if (!late.ok()) return late.status();
  std::optional<std::string> name;
  if (auto it = args.options.find("name"); it != args.options.end()) name = it->second;
  auto request = LiveRequestFromBundle(args.positional.at(0), name, *late);
  if (!request.ok()) return request.status();
  auto created = link.Create(*request);
  if (!created.ok()) return created.status();
  out << "created live experiment " << created->experiment << ": " << created->sensor_count << " sensors, "
      << request->signals.size() << " signals, rows may arrive " << Fixed(created->late_window_s, 1) << " s late, on "
      << link.source().server().text << "\n";
  return Status::Ok();
}

Status LiveClose(const Arguments& args, LiveLink& link, std::ostream& out) {
  auto closed = link.Close(args.positional.at(0));
  if (!closed.ok()) return closed.status();
  PrintClosed(*closed, "on " + link.source().server().text, out);
  return Status::Ok();
}

}  // namespace

bool IsLiveCommand(std::string_view c) {
  return c == "live-create" || c == "ingest" || c == "replay" || c == "live-close";
}

Status RunLiveCommand(const Arguments& args, ClientSource& source, std::ostream& out, std::ostream& err) {
  // The feeders outlast a server restart; the one-shot commands say at once that it is not there.
  const bool feeder = args.command == "ingest" || args.command == "replay";
  LiveLink link(source, err, feeder);
  if (args.command == "live-create") return LiveCreate(args, link, out);
  if (args.command == "live-close") return LiveClose(args, link, out);
  if (args.command == "ingest") return RunIngest(args, link, out);
  return RunReplay(args, link, out);
}

}  // namespace ts::cli
