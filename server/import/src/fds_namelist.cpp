#include "fds_namelist.h"

#include <cctype>

#include "numbers.h"
#include "text_file.h"
#include "utf8.h"

namespace ts::import {
namespace {

bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// A cursor over the file that counts lines.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  std::size_t line() const { return line_; }
  std::size_t pos() const { return pos_; }
  void Next() {
    if (text_[pos_] == '\n') ++line_;
    ++pos_;
  }
  // Blanks, line breaks, commas and '!' comments inside a record.
  void SkipSeparators(bool commas) {
    while (!AtEnd()) {
      char c = Peek();
      if (c == '!') {
        while (!AtEnd() && Peek() != '\n') Next();
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || (commas && c == ',')) {
        Next();
      } else {
        return;
      }
    }
  }
  std::string TakeName() {
    std::string out;
    while (!AtEnd() && IsNameChar(Peek())) {
      out += Peek();
      Next();
    }
    return out;
  }
  // Moves to the next line whose first non-blank character is '&'; false at the end.
  bool SeekRecord() {
    bool line_start = pos_ == 0;
    while (!AtEnd()) {
      char c = Peek();
      if (c == '&' && line_start) return true;
      if (c == '\n') {
        line_start = true;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        line_start = false;
      }
      Next();
    }
    return false;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// Reads one value (quoted string or bare token); the scanner stands on its first character.
Result<NamelistValue> TakeValue(Scanner& s, const std::filesystem::path& path) {
  NamelistValue value;
  char q = s.Peek();
  if (q == '\'' || q == '"') {
    std::size_t start = s.line();
    s.Next();
    while (true) {
      if (s.AtEnd()) return ErrorAt(path, start, "quoted value is never closed");
      char c = s.Peek();
      if (c == q) {
        s.Next();
        if (s.Peek() != q) break;  // a doubled quote is a quote character
      }
      value.text += c;
      s.Next();
    }
    value.quoted = true;
    return value;
  }
  while (!s.AtEnd()) {
    char c = s.Peek();
    if (c == ',' || c == '/' || c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '!') break;
    value.text += c;
    s.Next();
  }
  return value;
}

// Whether the bare word at the cursor is a parameter name: a name, then optionally (...), then '='.
bool AtParamName(const Scanner& s) {
  std::size_t i = 0;
  if (!std::isalpha(static_cast<unsigned char>(s.Peek()))) return false;
  while (IsNameChar(s.Peek(i))) ++i;
  auto skip_blanks = [&] {
    while (s.Peek(i) == ' ' || s.Peek(i) == '\t') ++i;
  };
  skip_blanks();
  if (s.Peek(i) == '(') {
    while (s.Peek(i) != ')' && s.Peek(i) != '\0' && s.Peek(i) != '\n') ++i;
    if (s.Peek(i) != ')') return false;
    ++i;
    skip_blanks();
  }
  return s.Peek(i) == '=';
}

Result<NamelistRecord> TakeRecord(Scanner& s, const std::filesystem::path& path) {
  NamelistRecord record;
  record.line = s.line();
  s.Next();  // '&'
  record.group = Upper(s.TakeName());
  while (true) {
    s.SkipSeparators(true);
    if (s.AtEnd()) return ErrorAt(path, record.line, "&" + record.group + ": record never ends (no '/')");
    if (s.Peek() == '/') {
      s.Next();
      return record;
    }
    if (!AtParamName(s)) {
      return ErrorAt(path, s.line(),
                     "&" + record.group + ": expected NAME=value, found " + Quote(std::string(1, s.Peek())));
    }
    NamelistParam param;
    param.line = s.line();
    param.name = Upper(s.TakeName());
    while (s.Peek() != '=') s.Next();  // blanks and an index such as (1:6)
    s.Next();
    while (true) {
      s.SkipSeparators(true);
      if (s.AtEnd() || s.Peek() == '/' || AtParamName(s)) break;
      Result<NamelistValue> v = TakeValue(s, path);
      if (!v.ok()) return v.status();
      // Values become names, titles and notes, all stored and sent as UTF-8 text.
      if (!IsValidUtf8(v->text))
        return ErrorAt(path, param.line, "&" + record.group + " " + param.name + ": the value is not valid UTF-8");
      param.values.push_back(std::move(v).value());
    }
    record.params.push_back(std::move(param));
  }
}

}  // namespace

const NamelistParam* NamelistRecord::Find(std::string_view name) const {
  for (const NamelistParam& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

std::optional<std::string> NamelistRecord::String(std::string_view name) const {
  const NamelistParam* p = Find(name);
  if (p == nullptr || p->values.empty()) return std::nullopt;
  return p->values.front().text;
}

Result<std::vector<NamelistRecord>> ParseNamelists(std::string_view text, const std::filesystem::path& path) {
  Scanner s(text);
  std::vector<NamelistRecord> records;
  while (s.SeekRecord()) {
    Result<NamelistRecord> r = TakeRecord(s, path);
    if (!r.ok()) return r.status();
    records.push_back(std::move(r).value());
  }
  return records;
}

Result<std::vector<double>> NumbersOf(const NamelistRecord& record, const NamelistParam& param, std::size_t count,
                                      const std::filesystem::path& path) {
  std::string field = "&" + record.group + " " + param.name;
  std::vector<double> out;
  for (const NamelistValue& v : param.values) {
    // Fortran also writes exponents with D (1.5D-3) and repeats as N*value (3*0.0).
    std::string text = v.text;
    for (char& c : text)
      if (c == 'd' || c == 'D') c = 'E';
    std::size_t repeat = 1;
    if (std::size_t star = text.find('*'); star != std::string::npos && !v.quoted) {
      std::optional<double> n = ParseDouble(text.substr(0, star));
      if (!n || *n < 1 || *n > 1e6 || *n != static_cast<double>(static_cast<std::size_t>(*n)))
        return ErrorAt(path, param.line, field + ": " + Quote(v.text) + " is not a number");
      repeat = static_cast<std::size_t>(*n);
      text = text.substr(star + 1);
    }
    std::optional<double> d = v.quoted ? std::nullopt : ParseDouble(text);
    if (!d) return ErrorAt(path, param.line, field + ": " + Quote(v.text) + " is not a number");
    out.insert(out.end(), repeat, *d);
  }
  if (out.size() != count)
    return ErrorAt(path, param.line,
                   field + ": expected " + std::to_string(count) + " numbers, found " + std::to_string(out.size()));
  return out;
}

}  // namespace ts::import
