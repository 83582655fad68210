// The text of the CLI's --json output, from a document built with nlohmann-json (ts/json.h):
// compact, members in the order they were inserted, and numbers spelled as docs/cli.md's contract
// has always had them. That is why this is not nlohmann's dump(): dump() writes a double that
// holds a whole number as 2.0, and large and small ones in its own style (100000000000000000000.0
// for 1e20), where we write the shortest form that reads back to the same double (std::to_chars:
// 2, 1e+20, 0.1), and NaN and infinities as null. Everything else is nlohmann's (strings escaped
// its way, ill-formed UTF-8 as U+FFFD). Pure function.
#pragma once

#include <string>

#include "ts/json.h"

namespace ts::cli {

std::string JsonText(const Json& document);

}  // namespace ts::cli
