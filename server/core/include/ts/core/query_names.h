// The names of a question's choices as the wire, the CLI and the docs spell them ("seed", "fds",
// "light", "trapezoid", ...), each table written once: the service reads requests with them, the
// CLI reads its options and writes its requests with them. Pure, constexpr data.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "ts/core/dose.h"
#include "ts/core/route_dose.h"

namespace ts::core {

template <typename E>
struct NamedChoice {
  std::string_view name;
  E value;
};

// DoseOptions.mode; default seed.
inline constexpr std::array<NamedChoice<DoseMode>, 2> kDoseModeNames{
    {{"seed", DoseMode::kSeed}, {"fds", DoseMode::kFds}}};
// DoseOptions.activity; default light.
inline constexpr std::array<NamedChoice<Activity>, 3> kActivityNames{
    {{"rest", Activity::kRest}, {"light", Activity::kLight}, {"heavy", Activity::kHeavy}}};
// DoseQuery.rule; default trapezoid.
inline constexpr std::array<NamedChoice<DoseRule>, 2> kDoseRuleNames{
    {{"trapezoid", DoseRule::kTrapezoid}, {"seed-samples", DoseRule::kSeedSamples}}};

// The value named `name`, or none.
template <typename E, std::size_t N>
constexpr std::optional<E> ParseChoice(const std::array<NamedChoice<E>, N>& names, std::string_view name) {
  for (const auto& choice : names)
    if (choice.name == name) return choice.value;
  return std::nullopt;
}

// The name of `value` ("" when the table lacks it, which is a bug).
template <typename E, std::size_t N>
constexpr std::string_view ChoiceName(const std::array<NamedChoice<E>, N>& names, E value) {
  for (const auto& choice : names)
    if (choice.value == value) return choice.name;
  return {};
}

// "rest, light or heavy" (last_separator " or "), "rest, light, heavy" (", ").
template <typename E, std::size_t N>
std::string ChoiceList(const std::array<NamedChoice<E>, N>& names, std::string_view last_separator) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? last_separator : std::string_view(", ");
    out += names[i].name;
  }
  return out;
}

}  // namespace ts::core
