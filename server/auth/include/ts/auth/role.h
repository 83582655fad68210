// What a connection may do, from the token it presented in Hello (proto/README.md, "Tokens and
// roles"). Roles are ordered: each one may do everything the ones below it may.
//   kNone  - no valid token while the server requires one to read: only the handshake.
//   kRead  - lists, metadata, frames, scenes, queries, shared sessions.
//   kWrite - also uploads, imports and deletes.
//   kAdmin - also replaces an existing experiment on import.
// Pure values and functions, thread-safe.
#pragma once

#include <optional>
#include <string_view>

namespace ts::auth {

enum class Role { kNone = 0, kRead = 1, kWrite = 2, kAdmin = 3 };

// "none", "read", "write", "admin": the names the token file and HelloReply.role use.
std::string_view RoleName(Role role);
// The role named `name` ("read", "write" or "admin"; "none" is not a name a token file may give).
std::optional<Role> ParseRole(std::string_view name);
// Whether `held` allows what `needed` allows.
constexpr bool Allows(Role held, Role needed) { return static_cast<int>(held) >= static_cast<int>(needed); }

}  // namespace ts::auth
