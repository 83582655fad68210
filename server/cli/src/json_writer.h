// A minimal streaming JSON writer for the CLI's --json output: objects, arrays, strings (escaped),
// numbers (shortest round-trip; NaN and infinities as null) and booleans. Not thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ts::cli {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  // Inside an object: the next value's key.
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  JsonWriter& Number(double value);
  JsonWriter& Int(long long value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();
  // Writes one value with `write(*this)`: for values that need a helper (an optional, a point).
  template <typename F>
  JsonWriter& Call(F&& write) {
    write(*this);
    return *this;
  }

  const std::string& str() const { return out_; }

 private:
  void BeforeValue();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace ts::cli
