#include "ts/server/limits.h"

#include <sys/resource.h>

#include <algorithm>
#include <memory>

namespace ts::server {

std::uint64_t RaiseOpenFileLimit() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0) return 1024;
  if (limit.rlim_cur < limit.rlim_max) {
    rlimit raised = limit;
    raised.rlim_cur = limit.rlim_max;
    if (::setrlimit(RLIMIT_NOFILE, &raised) == 0) limit = raised;
  }
  return limit.rlim_cur;
}

std::size_t MaxConnectionsFor(std::uint64_t open_files, std::size_t descriptors_each) {
  const std::uint64_t usable = open_files > 2 * kReservedDescriptors ? open_files - kReservedDescriptors : open_files / 2;
  return static_cast<std::size_t>(std::max<std::uint64_t>(1, usable / std::max<std::size_t>(1, descriptors_each)));
}

void ApplyDefaultLimits(net::SessionOptions& session, std::size_t descriptors_each) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  if (!session.inbound_budget)
    session.inbound_budget = std::make_shared<net::ByteBudget>(kDefaultMaxBufferedMib * kMiB, "--max-buffered-mib");
  if (!session.outbound_budget)
    session.outbound_budget = std::make_shared<net::ByteBudget>(kDefaultMaxQueuedMib * kMiB, "--max-queued-mib");
  if (session.max_connections == 0) session.max_connections = MaxConnectionsFor(RaiseOpenFileLimit(), descriptors_each);
}

}  // namespace ts::server
