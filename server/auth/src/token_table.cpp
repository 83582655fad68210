#include "ts/auth/token_table.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

namespace ts::auth {
namespace {

constexpr std::size_t kMaxFileBytes = 1 << 20;  // a token file is small; anything larger is a mistake

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The blank-separated words of `line`.
std::vector<std::string_view> Words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsBlank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !IsBlank(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::string Octal(unsigned mode) { return fmt::format("{:04o}", mode & 07777u); }

// Checks one token; the reason it is unusable, or "".
std::string TokenProblem(std::string_view token) {
  if (token.size() < TokenTable::kMinTokenBytes)
    return "too short (" + std::to_string(token.size()) + " characters; at least " +
           std::to_string(TokenTable::kMinTokenBytes) + ")";
  if (token.size() > TokenTable::kMaxTokenBytes)
    return "too long (at most " + std::to_string(TokenTable::kMaxTokenBytes) + " characters)";
  for (char c : token) {
    if (c < 0x21 || c > 0x7e || c == '#') return "holds a character other than printable ASCII (or '#')";
  }
  return "";
}

}  // namespace

bool ConstantTimeEquals(std::string_view a, std::string_view b) {
  // Every byte of `a` is looked at, against b cycled, and the lengths enter the same accumulator:
  // no branch depends on the contents, so the time tells nothing of where a mismatch lies.
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i % b.size()]);
  }
  return diff == 0;
}

Result<TokenTable> TokenTable::Parse(std::string_view text, std::string_view source) {
  std::vector<Entry> entries;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::string where = std::string(source) + ":" + std::to_string(line_no) + ": ";
    const auto words = Words(line);
    if (words.empty() || words[0].front() == '#') continue;
    if (words.size() != 2) {
      return Status::InvalidArgument(where + "expected 'TOKEN ROLE', found " + std::to_string(words.size()) +
                                     (words.size() == 1 ? " field" : " fields"));
    }
    // The token itself is never quoted back: the message may end up in a log.
    if (const std::string problem = TokenProblem(words[0]); !problem.empty()) {
      return Status::InvalidArgument(where + "token: " + problem);
    }
    const auto role = ParseRole(words[1]);
    if (!role) {
      return Status::InvalidArgument(where + "role: '" + std::string(words[1]).substr(0, 32) +
                                     "' is not a role (read, write or admin)");
    }
    for (const Entry& e : entries) {
      if (e.token == words[0]) {
        return Status::InvalidArgument(where + "token: the same token as on " + e.grant.token_id);
      }
    }
    entries.push_back({std::string(words[0]), {*role, "line" + std::to_string(line_no)}});
  }
  if (entries.empty()) return Status::InvalidArgument(std::string(source) + ": holds no token ('TOKEN ROLE' lines)");
  return TokenTable(std::move(entries));
}

Result<TokenTable> TokenTable::Load(const std::filesystem::path& file) {
  const std::string name = file.string();
  // The mode is checked on the open descriptor, so the file read is the file checked.
  const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT) return Status::NotFound("token file '" + name + "' does not exist");
    return Status::IoError("token file '" + name + "' cannot be opened: " + std::strerror(err));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return Status::IoError("token file '" + name + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return Status::InvalidArgument("token file '" + name + "' is not a regular file");
  if ((st.st_mode & 077u) != 0) {
    return Status::PermissionDenied("token file '" + name + "' is open to group or others (mode " +
                                    Octal(st.st_mode) + "); make it private: chmod 600 " + name);
  }
  if (static_cast<unsigned long long>(st.st_size) > kMaxFileBytes) {
    return Status::InvalidArgument("token file '" + name + "' is larger than 1 MiB");
  }
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Status::IoError("token file '" + name + "' cannot be read: " + std::strerror(errno));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > kMaxFileBytes) return Status::InvalidArgument("token file '" + name + "' is larger than 1 MiB");
  }
  return Parse(text, name);
}

std::optional<Grant> TokenTable::Find(std::string_view token) const {
  // Lengths outside the valid range are public knowledge (the format says so): refuse them at once.
  if (token.size() < kMinTokenBytes || token.size() > kMaxTokenBytes) return std::nullopt;
  // Every entry is compared, whatever matched before, so the time does not tell which line matched.
  const Entry* found = nullptr;
  for (const Entry& e : entries_) {
    const bool equal = ConstantTimeEquals(token, e.token);
    found = equal ? &e : found;
  }
  if (found == nullptr) return std::nullopt;
  return found->grant;
}

}  // namespace ts::auth
