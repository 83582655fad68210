// Strict number parsing and shortest round-trip formatting for the importers and the exporter.
//
// Parsing accepts exactly what std::from_chars accepts after trimming blanks and one leading '+'
// (Fortran writes " 2.0000000E+001"); "12abc", "inf" and "nan" words are rejected, so a typo never
// becomes a value. Formatting gives the shortest text that parses back to the same bits.
// Pure functions, thread-safe.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ts::import {

// Blanks (space, tab) removed from both ends.
std::string_view Trim(std::string_view text);

// A finite double spelled by the whole of `text`, or nothing.
std::optional<double> ParseDouble(std::string_view text);

// A finite float spelled by the whole of `text` (rounded once, straight from the decimal text, so
// that FormatFloat's output comes back bit for bit), or nothing. Values beyond float's range fail.
std::optional<float> ParseFloat(std::string_view text);

// A cell of a series table: empty or exactly "NaN" is a missing sample.
bool IsMissingCell(std::string_view text);

// Shortest round-trip text: plain decimal while short ("0.1", "2507", "0.00007"), else scientific
// ("1e-30"). NaN and infinities as "nan", "inf", "-inf".
std::string FormatDouble(double value);
std::string FormatFloat(float value);

}  // namespace ts::import
