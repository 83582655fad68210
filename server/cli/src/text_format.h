// Number formatting shared by the CLI's readable (non-JSON) outputs.
#pragma once

#include <string>

namespace ts::cli {

// `v` with `decimals` digits after the point; "-" for NaN or infinity.
std::string Fixed(double v, int decimals = 2);

}  // namespace ts::cli
