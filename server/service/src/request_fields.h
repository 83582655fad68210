// What the service's request conversions share: vectors to and from the wire, the size-limit
// refusal, and a named choice read with its default. Internal to ts_service. Pure, thread-safe.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "ts/core/experiment.h"
#include "ts/core/query_names.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::service {

inline core::Vec3 FromVec(const ::tunnelsight::v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

inline void ToVec(const core::Vec3& p, ::tunnelsight::v1::Vec3* out) {
  out->set_x(p.x);
  out->set_y(p.y);
  out->set_z(p.z);
}

// RESOURCE_EXHAUSTED "N WHAT exceed the limit of LIMIT", naming `field`.
inline Status TooMany(std::size_t n, std::size_t limit, const std::string& what, std::string field) {
  return Status::ResourceExhausted(std::to_string(n) + " " + what + " exceed the limit of " + std::to_string(limit),
                                   std::move(field));
}

// One of `names`, `fallback` for "" (the request left it out); `field` names the request field.
template <typename E, std::size_t N>
Result<E> Choose(const std::string& text, const std::array<core::NamedChoice<E>, N>& names, E fallback,
                 const std::string& field) {
  if (text.empty()) return fallback;
  if (auto value = core::ParseChoice(names, text)) return *value;
  return Status::InvalidArgument("unknown " + field + " '" + text + "' (known: " + core::ChoiceList(names, ", ") + ")",
                                 field);
}

}  // namespace ts::service
