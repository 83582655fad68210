// The token table: which access token grants which role, read from the server's --tokens file.
//
// File format (proto/README.md, "Tokens and roles"): one token per line, `TOKEN ROLE`, separated by
// spaces or tabs, ROLE one of read, write, admin; lines whose first non-blank character is '#' and
// blank lines are ignored. A token is 16 to 256 printable ASCII characters without '#'. Every
// error names the file, the line and the field: "/etc/ts/tokens:3: role: 'writer' is not a role
// (read, write or admin)". The file is refused when its group or others may read or write it
// (mode & 077), or when it holds no token.
//
// Find compares the presented token with every stored one in time that depends only on the
// presented token's length and the table's size, never on where the first differing byte lies.
// Thread-safety: a loaded table is immutable; Find may be called from any thread.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ts/auth/role.h"
#include "ts/status.h"

namespace ts::auth {

// What a token grants: its role and a short name of it for logs that reveals nothing of the token.
struct Grant {
  Role role = Role::kNone;
  std::string token_id;  // "line3": the token file line it came from
};

class TokenTable {
 public:
  static constexpr std::size_t kMinTokenBytes = 16;
  static constexpr std::size_t kMaxTokenBytes = 256;

  // Reads `file`. kNotFound when it does not exist, kPermissionDenied when group or others have
  // any access to it (the message says which mode it has and how to fix it), kInvalidArgument for a
  // malformed line, a duplicated token or a file without tokens, kIoError when it cannot be read.
  static Result<TokenTable> Load(const std::filesystem::path& file);
  // Parses `text` as the contents of a token file called `source` (used only in messages).
  static Result<TokenTable> Parse(std::string_view text, std::string_view source);

  // The grant of `token`, or nullopt when it matches no stored token (also for "").
  std::optional<Grant> Find(std::string_view token) const;

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::string token;
    Grant grant;
  };
  explicit TokenTable(std::vector<Entry> entries) : entries_(std::move(entries)) {}

  std::vector<Entry> entries_;
};

// Whether `a` and `b` are equal, in time that depends on a.size() only (not on b, nor on where
// they differ). REQUIRES: !b.empty().
bool ConstantTimeEquals(std::string_view a, std::string_view b);

}  // namespace ts::auth
