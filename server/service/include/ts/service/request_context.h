// Who is asking: what the network layer knows about the connection a request came on, passed to
// the service with every request so that it can refuse what the connection's role does not allow.
// A plain value; copy freely.
#pragma once

#include <string>

#include "ts/auth/role.h"

namespace ts::service {

struct RequestContext {
  auth::Role role = auth::Role::kRead;  // from the Hello token (kRead when the server needs none)
  std::string peer;                     // "127.0.0.1:50312", for logs and errors
  std::string token_id;                 // a short, non-secret name of the token used ("" for none), for logs
};

}  // namespace ts::service
