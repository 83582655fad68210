#include "csv_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string_view>
#include <system_error>

#include "text_file.h"

namespace ts::import {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

}  // namespace

Result<std::unique_ptr<CsvFile>> CsvFile::Open(const std::filesystem::path& path, std::size_t read_bytes) {
  TS_RETURN_IF_ERROR(CheckReadableFile(path));
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::IoError(path.string() + ": cannot open: " + std::strerror(errno));
  // The file is read front to back, once or twice: the kernel may read ahead generously.
  (void)::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
  return std::unique_ptr<CsvFile>(new CsvFile(path, fd, read_bytes));
}

CsvFile::~CsvFile() {
  if (fd_ >= 0) ::close(fd_);
}

Status CsvFile::Fill() {
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  // Doubling, so that a record longer than the buffer is rescanned a bounded number of times.
  if (end_ == buffer_.size()) buffer_.resize(std::max(read_bytes_, 2 * buffer_.size()));
  while (end_ < buffer_.size() && !eof_) {
    const ssize_t n = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Status::IoError(path_.string() + ": read failed: " + std::strerror(errno));
    }
    if (n == 0) eof_ = true;
    end_ += static_cast<std::size_t>(n);
  }
  return Status::Ok();
}

Result<bool> CsvFile::Next(CsvRecordView& record) {
  if (!started_) {
    while (end_ - begin_ < kBom.size() && !eof_) TS_RETURN_IF_ERROR(Fill());
    if (std::string_view(buffer_.data() + begin_, end_ - begin_).substr(0, kBom.size()) == kBom) begin_ += kBom.size();
    started_ = true;
  }
  for (;;) {
    const std::string_view text(buffer_.data() + begin_, end_ - begin_);
    std::size_t pos = 0;
    switch (scanner_.Scan(text, eof_, pos, line_, record)) {
      case CsvScanner::Outcome::kRecord:
        begin_ += pos;
        return true;
      case CsvScanner::Outcome::kEnd:
        return false;
      case CsvScanner::Outcome::kOpenQuote:
        return ErrorAt(path_, scanner_.open_quote_line(), "quoted field is never closed");
      case CsvScanner::Outcome::kNeedMore:
        TS_RETURN_IF_ERROR(Fill());
        break;
    }
  }
}

Status CsvFile::Rewind() {
  if (::lseek(fd_, 0, SEEK_SET) != 0)
    return Status::IoError(path_.string() + ": cannot go back to its start: " + std::strerror(errno));
  begin_ = end_ = 0;
  eof_ = false;
  started_ = false;
  line_ = 1;
  return Status::Ok();
}

}  // namespace ts::import
