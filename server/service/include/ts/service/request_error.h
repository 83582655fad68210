// A failed request as the service reports it: a Status plus the request field it concerns, the two
// things an ErrorReply carries. Plain values.
#pragma once

#include <string>
#include <variant>

#include "ts/status.h"

namespace ts::service {

struct RequestError {
  Status status;      // never OK
  std::string field;  // "experiment", "nx", "fields", ... or "" when no one field is to blame
};

// A checked value: T, or why the request cannot be served.
template <typename T>
using Checked = std::variant<T, RequestError>;

}  // namespace ts::service
