// An experiment handed to the store piece by piece (ExperimentStore::ImportFrom), so that an import
// holds one batch of rows at a time rather than the whole experiment: the information and the
// sensors up front, the series as tables of rows sampled at common times (the readings: one series
// per sensor; the signals: one per signal). The store reads each table through twice, in order:
// once to check it and take its checksums, before its write transaction, and once to write it.
//
// A source is driven by one thread at a time (the one calling ImportFrom); it is not thread-safe.
// Its errors (bad input) are returned by ImportFrom unchanged, and the import is not stored.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::store {

// Rows of a table of series: row r's time is times_s[r], and series s's value at that time is
// values[s * capacity + r] (NaN where missing), for r < rows.
struct RowBatch {
  std::size_t capacity = 0;     // rows it holds at most
  std::size_t rows = 0;         // rows filled by the last RowSource::Next
  std::vector<double> times_s;  // capacity entries
  std::vector<float> values;    // capacity * series entries
};

// A table of series sampled at common, strictly increasing times, read a batch of rows at a time.
class RowSource {
 public:
  virtual ~RowSource() = default;
  // The rows it holds, as far as known before reading them (sizes the batches; the count that
  // matters is what Next hands out).
  virtual std::size_t row_count_hint() const = 0;
  // Back to the first row. Called before each reading through.
  virtual Status Rewind() = 0;
  // Fills `batch` with the next rows, at most batch.capacity, and sets batch.rows (0 at the end).
  // An error ends the import.
  virtual Status Next(RowBatch& batch) = 0;
};

// The signals of an experiment: their names, and their table (one series per name, in order).
// table is nullptr when the experiment has no signals table.
struct SignalTable {
  std::vector<std::string> names;
  RowSource* table = nullptr;
};

class ExperimentSource {
 public:
  virtual ~ExperimentSource() = default;
  virtual const core::ExperimentInfo& info() const = 0;
  // The sensors in import order, their series left empty: sensor i's samples are series i of
  // readings().
  virtual const std::vector<core::Sensor>& sensors() const = 0;
  virtual RowSource& readings() = 0;
  // The signals. Called once, after the readings were read through once: a source that checks
  // its input reports a bad readings table before a bad signals table.
  virtual Result<SignalTable> Signals() = 0;
};

}  // namespace ts::store
