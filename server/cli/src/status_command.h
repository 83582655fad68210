// `tunnelsight status [--json]`: the server's health as ServerStatusReply says it (the same numbers
// as its Prometheus metrics, docs/metrics.md): version, uptime, connections, sessions, scenes,
// experiments (live ones), frames computed, the frame cache's size and hit rate, resident memory,
// and the requests answered by kind and outcome with their count and mean time. With --server it
// asks that server; with --db the service run in this process on the file (no connections are
// counted there, and the uptime and memory are this command's own). PrintStatus is a pure function
// of its arguments. Not thread-safe (one source, one thread).
#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "arguments.h"
#include "client_source.h"
#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::cli {

bool IsStatusCommand(std::string_view command);
// REQUIRES: IsStatusCommand(args.command).
Status RunStatusCommand(const Arguments& args, ClientSource& source, std::ostream& out);

// `where` ("on HOST:PORT", "in FILE") follows the version on the first line of the table.
void PrintStatus(const client::ServerStatus& status, const std::string& where, bool json, std::ostream& out);

}  // namespace ts::cli
