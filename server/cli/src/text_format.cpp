#include "text_format.h"

#include <cmath>
#include <cstdio>

namespace ts::cli {

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace ts::cli
