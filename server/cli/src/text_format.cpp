#include "text_format.h"

#include <fmt/format.h>

#include <cmath>

namespace ts::cli {

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace ts::cli
