// UTF-8 well-formedness (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), for
// the importers: text they store ends up in protobuf strings and TOML files, both UTF-8 only.
// Pure functions, thread-safe.
#pragma once

#include <cstddef>
#include <string_view>

namespace ts::import {

// The length of the well-formed multi-byte UTF-8 sequence starting at `i`, or 0 (also for ASCII).
// REQUIRES: i < s.size().
std::size_t Utf8SequenceLength(std::string_view s, std::size_t i);

// Whether all of `s` is well-formed UTF-8.
bool IsValidUtf8(std::string_view s);

}  // namespace ts::import
