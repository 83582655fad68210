// Who may do what: the role a connection gets from the token in its Hello, the role each kind of
// request needs, and the sentence that refuses a request its connection's role does not allow.
//
//   reads (lists, metadata, frames, scenes, queries, sessions)  kRead; a connection without a token
//                                                                has kRead unless the server
//                                                                requires read tokens (then kNone)
//   BeginUpload, UploadChunk, Import, Delete                     kWrite
//   Import with replace                                          kAdmin
//
// Pure values and functions; an AccessPolicy is immutable once built and thread-safe to share.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "ts/auth/role.h"
#include "ts/auth/token_table.h"
#include "ts/status.h"

namespace ts::auth {

// What a request does, as far as permissions go.
enum class Action { kRead, kUpload, kImport, kReplace, kDelete, kRecordLive };

// The least role that may do `action`.
Role NeededRole(Action action);

// The refusal of `action` to a connection of role `held`, e.g. "deleting needs a token with role
// write or admin; this connection has role read". REQUIRES: !Allows(held, NeededRole(action)).
Status Refusal(Action action, Role held);

// The server's access rules: its token table (absent: started without --tokens) and whether reads
// need a token too.
struct AccessPolicy {
  std::optional<TokenTable> tokens;
  bool require_read_token = false;

  // The grant of a connection whose Hello carried `token` ("" for none). No token: kRead (kNone
  // when read tokens are required) with token_id "". A token that matches no entry, or any token
  // when the server has no table, is kPermissionDenied; the message never repeats the token.
  Result<Grant> Authenticate(std::string_view token) const;
};

}  // namespace ts::auth
