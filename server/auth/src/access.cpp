#include "ts/auth/access.h"

namespace ts::auth {
namespace {

std::string_view Verb(Action action) {
  switch (action) {
    case Action::kRead:
      return "reading";
    case Action::kUpload:
      return "uploading";
    case Action::kImport:
      return "importing";
    case Action::kReplace:
      return "replacing an experiment";
    case Action::kDelete:
      return "deleting";
    case Action::kRecordLive:
      return "recording a live experiment";
  }
  return "this request";
}

// "write or admin": the roles that allow `needed`, in order.
std::string RolesFrom(Role needed) {
  std::string out;
  const Role all[] = {Role::kRead, Role::kWrite, Role::kAdmin};
  int listed = 0, total = 0;
  for (Role r : all) total += Allows(r, needed) ? 1 : 0;
  for (Role r : all) {
    if (!Allows(r, needed)) continue;
    ++listed;
    if (listed > 1) out += listed == total ? " or " : ", ";
    out += RoleName(r);
  }
  return out;
}

}  // namespace

Role NeededRole(Action action) {
  switch (action) {
    case Action::kRead:
      return Role::kRead;
    case Action::kUpload:
    case Action::kImport:
    case Action::kDelete:
    case Action::kRecordLive:
      return Role::kWrite;
    case Action::kReplace:
      return Role::kAdmin;
  }
  return Role::kAdmin;
}

Status Refusal(Action action, Role held) {
  const Role needed = NeededRole(action);
  const std::string has =
      held == Role::kNone ? "this connection has no token" : "this connection has role " + std::string(RoleName(held));
  return Status::PermissionDenied(std::string(Verb(action)) + " needs a token with role " + RolesFrom(needed) + "; " +
                                  has);
}

Result<Grant> AccessPolicy::Authenticate(std::string_view token) const {
  if (token.empty()) return Grant{require_read_token ? Role::kNone : Role::kRead, ""};
  if (!tokens) return Status::PermissionDenied("this server accepts no tokens (it was started without --tokens)");
  auto grant = tokens->Find(token);
  if (!grant) return Status::PermissionDenied("the token is not valid on this server");
  return *grant;
}

}  // namespace ts::auth
