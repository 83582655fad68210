// The commands that change a server's store, remote mode: `import BUNDLE_DIR [--replace]` (the
// bundle uploaded with a progress line on `err`, then imported by the server with the same importer
// as local mode) and `delete NAME`. Both need a token of role write (replace: admin); a refusal is
// the server's one-line message. Not thread-safe.
#pragma once

#include <ostream>

#include "arguments.h"
#include "client_source.h"
#include "ts/status.h"

namespace ts::cli {

// REQUIRES: args.server and args.command is "import" or "delete". `terminal`: whether `err` is one.
Status RunRemoteWrite(const Arguments& args, ClientSource& source, std::ostream& out, std::ostream& err, bool terminal);

}  // namespace ts::cli
