#include "option_values.h"

#include <optional>
#include <vector>

namespace ts::viewer {
namespace {

// `text` split at commas into exactly `count` finite numbers.
std::optional<std::vector<double>> Numbers(std::string_view text, std::size_t count) {
  std::vector<double> parts;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    const auto number = cmdline::ParseNumber(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
    if (!number || parts.size() == count) return std::nullopt;
    parts.push_back(*number);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (parts.size() != count) return std::nullopt;
  return parts;
}

}  // namespace

cmdline::Parser<glm::vec3> PointValue() {
  return [](std::string_view text) -> Result<glm::vec3> {
    const auto p = Numbers(text, 3);
    if (!p) return cmdline::NotA(text, "X,Y,Z in metres");
    return glm::vec3(static_cast<float>((*p)[0]), static_cast<float>((*p)[1]), static_cast<float>((*p)[2]));
  };
}

cmdline::Parser<glm::dvec2> PixelValue() {
  return [](std::string_view text) -> Result<glm::dvec2> {
    const auto p = Numbers(text, 2);
    if (!p) return cmdline::NotA(text, "PX,PY in pixels");
    return glm::dvec2((*p)[0], (*p)[1]);
  };
}

cmdline::Parser<glm::ivec2> TileValue() {
  return [](std::string_view text) -> Result<glm::ivec2> {
    const std::size_t comma = text.find(',');
    const auto c = cmdline::ParseWhole<int>(text.substr(0, comma));
    const auto r = comma == std::string_view::npos ? std::nullopt : cmdline::ParseWhole<int>(text.substr(comma + 1));
    if (!c || !r || *c < 0 || *r < 0) return cmdline::NotA(text, "C,R (whole numbers from 0)");
    return glm::ivec2(*c, *r);
  };
}

cmdline::Parser<SectionOption> SectionValue() {
  return [](std::string_view text) -> Result<SectionOption> {
    const std::string form = "x|y|z=POS[,FIELD]";
    if (text.find('=') != 1 || (text[0] != 'x' && text[0] != 'y' && text[0] != 'z')) return cmdline::NotA(text, form);
    SectionOption section;
    section.axis = text[0] - 'x';
    std::string_view position = text.substr(2);
    if (const std::size_t comma = position.find(','); comma != std::string_view::npos) {
      section.field = std::string(position.substr(comma + 1));
      position = position.substr(0, comma);
      if (!IsSectionField(section.field)) {
        std::string known;
        for (std::string_view name : SectionFieldNames()) known += (known.empty() ? "" : ", ") + std::string(name);
        return cmdline::NotA(text, form + " with FIELD one of " + known);
      }
    }
    const auto metres = cmdline::ParseNumber(position);
    if (!metres) return cmdline::NotA(text, form + " with POS in metres");
    section.position_m = *metres;
    return section;
  };
}

cmdline::Parser<std::string> SessionNameValue() {
  return [](std::string_view text) -> Result<std::string> {
    bool ok = !text.empty() && text.size() <= 64;
    for (char ch : text) {
      ok = ok && ((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                  ch == '.' || ch == '-');
    }
    if (!ok) return cmdline::NotA(text, "a session name ([A-Za-z0-9_.-], 1 to 64 characters)");
    return std::string(text);
  };
}

}  // namespace ts::viewer
