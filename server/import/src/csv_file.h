// A CSV file read record by record through a buffer of its own, never whole: what a reader holds
// is the buffer (kReadBytes, or the longest record if longer) and the current record's cells.
// Accepts exactly what ParseCsv accepts (the same CsvScanner), with the same errors.
// Owned and used by one thread at a time; failures are values.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <vector>

#include "csv.h"
#include "ts/status.h"

namespace ts::import {

class CsvFile {
 public:
  static constexpr std::size_t kReadBytes = std::size_t{1} << 20;

  // Opens `path` for reading. kNotFound "PATH: file not found", kInvalidArgument for a folder,
  // kIoError when it cannot be opened (as ReadTextFile). `read_bytes`: the size of each read
  // (tests use tiny ones to put record boundaries everywhere).
  static Result<std::unique_ptr<CsvFile>> Open(const std::filesystem::path& path, std::size_t read_bytes = kReadBytes);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  // The next record: true with `record` filled (its views valid until the next call of Next or
  // Rewind), false at the end of the file. kInvalidArgument "PATH:LINE: quoted field is never
  // closed" at the end of a file whose last quoted field is open; kIoError when a read fails.
  Result<bool> Next(CsvRecordView& record);
  // Back to the first record (line 1).
  Status Rewind();

  const std::filesystem::path& path() const { return path_; }

 private:
  CsvFile(std::filesystem::path path, int fd, std::size_t read_bytes)
      : path_(std::move(path)), fd_(fd), read_bytes_(read_bytes == 0 ? 1 : read_bytes) {}
  // Moves the unread bytes to the front of the buffer, grows it when they fill it, and reads on
  // until the buffer is full or the file ends.
  Status Fill();

  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t read_bytes_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // unread bytes: buffer_[begin_, end_)
  bool eof_ = false;                 // nothing follows buffer_[end_) in the file
  bool started_ = false;             // the byte-order mark, if any, has been skipped
  std::size_t line_ = 1;             // the line of the next record
  CsvScanner scanner_;
};

}  // namespace ts::import
