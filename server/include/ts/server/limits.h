// The server's resource limits where nobody set them: the defaults of main's flags, and what
// Server::Start fills in for a config that leaves a budget or the connection limit unset, so that a
// server started in-process (tests, tools) is bounded as the command's is. They keep a 2-core,
// 24 GB machine serving (proto/README.md, "Timeouts and flow control").
// Thread-safety: ApplyDefaultLimits changes the process's open-files limit: call it while starting.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ts/net/session.h"

namespace ts::server {

inline constexpr unsigned kDefaultMaxBufferedMib = 256;  // unfinished messages, server-wide
inline constexpr unsigned kDefaultMaxQueuedMib = 512;    // replies clients have not read, server-wide
// Descriptors kept back from the connections for the database, the listener and the log.
inline constexpr std::uint64_t kReservedDescriptors = 64;

// Raises the soft open-files limit to the hard one (each connection takes descriptors); the soft
// limit now (1024 when it cannot be read).
std::uint64_t RaiseOpenFileLimit();

// The connections `open_files` descriptors allow when each takes `descriptors_each`, the reserve kept.
std::size_t MaxConnectionsFor(std::uint64_t open_files, std::size_t descriptors_each);

// Fills in what `session` leaves unset: the two server-wide budgets at their defaults and, when
// max_connections is 0, the limit the raised open-files limit allows. Set values are kept.
void ApplyDefaultLimits(net::SessionOptions& session, std::size_t descriptors_each);

}  // namespace ts::server
