// The texts both halves of a session write (session.cpp and session_writer.cpp): a reply's outcome
// for the request log, a size for a limit's message, an error reply cut to the length echoed.
// Internal to ts::net. Pure functions; thread-safe.
#pragma once

#include <cstddef>
#include <string>

#include "ts/proto/envelope.h"

namespace ts::net::internal {

namespace v1 = ::tunnelsight::v1;

// "ok", or the error code's name ("INVALID_ARGUMENT").
inline std::string Outcome(const v1::Envelope& reply) {
  return reply.has_error() ? std::string(proto::ErrorCodeName(reply.error().code())) : "ok";
}

// "128 MiB" for whole mebibytes, else "1000 bytes".
inline std::string Mib(std::size_t bytes) {
  return bytes % (std::size_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

// An error reply's message cut to Session::kMaxEchoedBytes, so that a client's long text never
// comes back whole.
inline void CutErrorText(v1::Envelope& reply, std::size_t max) {
  if (!reply.has_error() || reply.error().message().size() <= max) return;
  std::string* text = reply.mutable_error()->mutable_message();
  const std::size_t full = text->size();
  text->resize(max);
  *text += "... (" + std::to_string(full) + " bytes, cut)";
}

}  // namespace ts::net::internal
