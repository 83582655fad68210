// The raw loopback TCP baseline the server's streaming is compared with, measured in the same run:
// an in-process Boost.Asio sender on 2 threads writes messages back to back to each of N
// connections (one async_write in flight per connection), and N reader threads read with blocking
// recv into a buffer and count the bytes. No framing, no parsing, no copies beyond the kernel's.
// With one distinct message every write copies the same cache-hot bytes; with as many distinct
// messages as the server's scene has keyframes, the sender reads from as much memory as the
// server's frame cache holds (each connection walks the messages from its own start), which is what
// the server's writes must do.
// Runs on its own threads and returns when they are joined; thread-safe (no shared state).
#pragma once

#include <sys/types.h>

#include <cstddef>

#include "throughput.h"
#include "ts/status.h"

namespace ts::bench {

// Where the sender runs: on 2 threads of this process (beside the readers), or on 2 threads of a
// child process (as the server is one: each switch between sender and reader then changes address
// space, as it does between the server and its clients).
enum class SenderPlacement { kSameProcess, kChildProcess };

// Aggregate bytes per second over `timing.measure_s`, after `timing.warmup_s`, to `clients`
// readers, each sent messages of `message_bytes` from `distinct_messages` (>= 1) different ones, with
// the CPU use over it (`server_pid` is the server's, idle meanwhile; -1 for none). kUnavailable when
// the sockets cannot be set up.
// With kChildProcess the CPU column `server_cores` is the sender child's.
Result<Throughput> MeasureRawLoopback(int clients, std::size_t message_bytes, std::size_t distinct_messages,
                                      SenderPlacement placement, const PhaseTiming& timing, pid_t server_pid);

// The child's side of kChildProcess: `ts_bench_server --raw-sender BYTES DISTINCT FD,FD,...` writes
// to the inherited sockets until killed. Returns the exit code (2: bad arguments).
int RunRawSender(int argc, char** argv);

}  // namespace ts::bench
