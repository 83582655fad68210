#include "json_text.h"

#include <charconv>
#include <cmath>

namespace ts::cli {
namespace {

void Append(const Json& value, std::string& out) {
  switch (value.type()) {
    case Json::value_t::object: {
      out += '{';
      for (auto member = value.begin(); member != value.end(); ++member) {
        if (member != value.begin()) out += ',';
        Append(Json(member.key()), out);
        out += ':';
        Append(member.value(), out);
      }
      out += '}';
      return;
    }
    case Json::value_t::array: {
      out += '[';
      for (auto element = value.begin(); element != value.end(); ++element) {
        if (element != value.begin()) out += ',';
        Append(*element, out);
      }
      out += ']';
      return;
    }
    case Json::value_t::number_float: {
      const double number = value.get<double>();
      if (!std::isfinite(number)) {
        out += "null";
        return;
      }
      char text[32];
      const auto written = std::to_chars(text, text + sizeof text, number);
      out.append(text, written.ptr);
      return;
    }
    default:  // null, booleans, integers and strings: nlohmann spells them as we always have
      out += value.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
}

}  // namespace

std::string JsonText(const Json& document) {
  std::string out;
  Append(document, out);
  return out;
}

}  // namespace ts::cli
