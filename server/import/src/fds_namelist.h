// The namelist records of an FDS input file ("&DEVC ID='TC1', XYZ=1,0.2,0.3 /").
//
// A record starts with '&' as the first non-blank character of a line and ends at the first '/'
// outside quotes; it may span lines. Text outside records is commentary and is ignored, as FDS
// does. Values are quoted strings (' or "), numbers, logicals or repeat counts, separated by
// commas or blanks; group and parameter names are upper-cased (Fortran is case-insensitive),
// an index such as XB(1:6) is dropped. Pure, thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ts/status.h"

namespace ts::import {

struct NamelistValue {
  std::string text;  // without quotes
  bool quoted = false;
};

struct NamelistParam {
  std::string name;      // upper case
  std::size_t line = 0;  // where the name is
  std::vector<NamelistValue> values;
};

struct NamelistRecord {
  std::string group;     // "DEVC", "MESH", ... (upper case)
  std::size_t line = 0;  // where '&' is
  std::vector<NamelistParam> params;

  const NamelistParam* Find(std::string_view name) const;
  // The parameter's first value as text, if present.
  std::optional<std::string> String(std::string_view name) const;
};

// Fails only on a record that never ends or a parameter without '='; the message names the line.
Result<std::vector<NamelistRecord>> ParseNamelists(std::string_view text, const std::filesystem::path& path);

// The parameter's values as exactly `count` numbers; an error naming path:line and
// "&GROUP NAME" otherwise.
Result<std::vector<double>> NumbersOf(const NamelistRecord& record, const NamelistParam& param, std::size_t count,
                                      const std::filesystem::path& path);

}  // namespace ts::import
