#include "xt_option.h"

#include <vector>

#include "options.h"
#include "ts/cmdline/values.h"

namespace ts::viewer {

Result<FrontOption> ParseFrontOption(std::string_view text) {
  const std::string form = "FIELD:LEVEL[,Z]";
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) return cmdline::NotA(text, form + ", e.g. temperature:50");
  FrontOption front;
  front.field = std::string(text.substr(0, colon));
  if (!IsSectionField(front.field) && front.field != "fed") {
    std::string known;
    for (std::string_view name : SectionFieldNames()) known += std::string(name) + ", ";
    return cmdline::NotA(text, form + " with FIELD one of " + known + "fed");
  }
  std::string_view rest = text.substr(colon + 1);
  const std::size_t comma = rest.find(',');
  const auto level = cmdline::ParseNumber(rest.substr(0, comma));
  if (!level) return cmdline::NotA(text, form + " with LEVEL a number in the field's unit");
  front.level = *level;
  if (comma != std::string_view::npos) {
    const auto z = cmdline::ParseNumber(rest.substr(comma + 1));
    if (!z) return cmdline::NotA(text, form + " with Z a height in metres");
    front.z_m = *z;
  }
  return front;
}

client::FrontRequest FrontRequestOf(const std::string& experiment, const FrontOption& front) {
  client::FrontRequest request;
  request.experiment = experiment;
  request.field = front.field;
  request.level = front.level;
  request.z_m = front.z_m;
  return request;
}

client::HistoryRequest HistoryRequestAt(const std::string& experiment, const std::array<double, 3>& point_m) {
  client::HistoryRequest request;
  request.experiment = experiment;
  request.fields = HistoryFieldNames();
  request.points = {point_m};
  return request;
}

const std::vector<std::string>& HistoryFieldNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (std::string_view name : SectionFieldNames()) out.emplace_back(name);
    out.emplace_back("fed");
    return out;
  }();
  return names;
}

}  // namespace ts::viewer
