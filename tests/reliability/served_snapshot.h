// What a server serves, written down as text so that two servers (one before a crash, one after)
// can be compared line by line: the experiment list, each experiment's metadata (every sensor and
// its sample counts) and a probe of temperature and CO at a few points at mid-record.
// Numbers are written with 17 significant digits, so equal text means equal values.
// Thread-safety: none needed (free functions, the Client is used from the calling thread).
#pragma once

#include <string>

#include "ts/client/client.h"
#include "ts/status.h"

namespace ts::testing {

// One line per fact, in a fixed order; the first failing request's Status otherwise.
Result<std::string> ServedSnapshot(client::Client& c);

// The lines of `before` missing from `after` (at most `at_most` of them), for failure messages.
std::string MissingLines(const std::string& before, const std::string& after, int at_most = 10);

}  // namespace ts::testing
