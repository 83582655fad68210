#include "ts/cmdline/report.h"

#include <iostream>
#include <vector>

namespace ts::cmdline {

int Refuse(std::string_view program, const Status& status, Refusal refusal, const std::string& usage) {
  std::cerr << program << ": " << status.message() << "\n" << (refusal == Refusal::kUsage ? usage : "");
  return 2;
}

std::optional<int> ParseOrExit(std::string_view program, const Declaration& declare, int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  Refusal refusal{};
  auto parsed = Parse(declare, args, &refusal);
  if (!parsed.ok()) return Refuse(program, parsed.status(), refusal, Help(declare));
  if (*parsed == Parsed::kHelp) {
    std::cout << Help(declare);
    return 0;
  }
  return std::nullopt;
}

}  // namespace ts::cmdline
