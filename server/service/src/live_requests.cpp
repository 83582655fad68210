#include "live_requests.h"

#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <system_error>

#include "ts/core/experiment.h"
#include "ts/import/bundle.h"
#include "ts/proto/envelope.h"
#include "ts/service/query_limits.h"

namespace ts::service {
namespace {

namespace v1 = ::tunnelsight::v1;

v1::Envelope Error(const Status& status, std::string field) {
  return proto::MakeErrorReply(0, status, std::move(field));
}

void ReplaceAll(std::string& text, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

// A private folder holding the two texts as experiment.toml and sensors.csv, removed with the object.
class ScratchBundle {
 public:
  static Result<ScratchBundle> Write(const std::filesystem::path& parent, const v1::CreateLiveRequest& request) {
    std::error_code ec;
    const std::filesystem::path base = parent.empty() ? std::filesystem::temp_directory_path(ec) : parent;
    std::string pattern = (base / "tunnelsight-live-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      return Status::IoError("cannot make a folder for the live experiment's files under " + base.string());
    ScratchBundle bundle(pattern);
    for (const auto& [name, text] :
         {std::pair{"experiment.toml", &request.experiment_toml()}, std::pair{"sensors.csv", &request.sensors_csv()}}) {
      std::ofstream out(bundle.dir_ / name, std::ios::binary);
      out << *text;
      if (!out.flush()) return Status::IoError("cannot write the live experiment's " + std::string(name));
    }
    return bundle;
  }
  ScratchBundle(ScratchBundle&& other) noexcept : dir_(std::move(other.dir_)) { other.dir_.clear(); }
  ScratchBundle& operator=(ScratchBundle&&) = delete;
  ~ScratchBundle() {
    std::error_code ignored;
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ignored);
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  explicit ScratchBundle(std::filesystem::path dir) : dir_(std::move(dir)) {}
  std::filesystem::path dir_;
};

// The reader's error in the request's terms: files by their bundle names, the field they came in.
Status InRequestTerms(const Status& status, const std::filesystem::path& dir) {
  std::string message = status.message();
  ReplaceAll(message, dir.string() + "/", "");
  ReplaceAll(message, dir.string(), "the bundle");
  std::string field = "experiment_toml";
  if (message.rfind("sensors.csv", 0) == 0) field = "sensors_csv";
  if (message.rfind("signals", 0) == 0) field = "signals";
  return Status(status.code(), message).WithField(field);
}

Result<store::LiveTable> TableOf(v1::LiveTable table) {
  switch (table) {
    case v1::LIVE_TABLE_READINGS:
      return store::LiveTable::kReadings;
    case v1::LIVE_TABLE_SIGNALS:
      return store::LiveTable::kSignals;
    default:
      return Status::InvalidArgument("table must be LIVE_TABLE_READINGS or LIVE_TABLE_SIGNALS", "table");
  }
}

// The batch as the store takes it: every column of the table, NaN where the batch carries none.
Result<store::LiveRows> FullRows(const v1::AppendRowsRequest& request, store::LiveTable table,
                                 std::vector<std::string> table_columns) {
  store::LiveRows rows;
  rows.table = table;
  rows.source = request.source().empty() ? "batch" : request.source();
  rows.first_line = request.first_line() > 0 ? request.first_line() : 1;
  const std::string what = table == store::LiveTable::kReadings ? "sensor" : "signal";
  std::map<std::string, std::size_t> index;
  for (std::size_t c = 0; c < table_columns.size(); ++c) index.emplace(table_columns[c], c);
  std::vector<std::size_t> target;
  std::set<std::string> seen;
  for (const std::string& column : request.columns()) {
    auto it = index.find(column);
    if (it == index.end())
      return Status::InvalidArgument(
          rows.source + ": column '" + column + "' is no " + what + " of experiment '" + request.experiment() + "'",
          "columns");
    if (!seen.insert(column).second)
      return Status::InvalidArgument(rows.source + ": column '" + column + "' appears twice", "columns");
    target.push_back(it->second);
  }
  const std::size_t n = static_cast<std::size_t>(request.times_s_size());
  const std::size_t carried = target.size();
  if (n > kMaxAppendRows)
    return Status::ResourceExhausted("a batch holds at most " + std::to_string(kMaxAppendRows) + " rows", "times_s");
  if (static_cast<std::size_t>(request.values_size()) != n * carried)
    return Status::InvalidArgument(rows.source + ": " + std::to_string(request.values_size()) + " values for " +
                                       std::to_string(n) + " rows of " + std::to_string(carried) + " columns",
                                   "values");
  if (n * table_columns.size() > kMaxAppendValues)
    return Status::ResourceExhausted("a batch holds at most " + std::to_string(kMaxAppendValues) +
                                         " values (rows x the table's columns): send fewer rows at a time",
                                     "times_s");
  const std::size_t width = table_columns.size();
  rows.values.assign(n * width, std::numeric_limits<float>::quiet_NaN());
  rows.times_s.assign(request.times_s().begin(), request.times_s().end());
  for (std::size_t r = 0; r < n; ++r) {
    const std::string line = rows.source + ":" + std::to_string(rows.first_line + std::int64_t(r));
    if (!std::isfinite(rows.times_s[r]))
      return Status::InvalidArgument(line + ": column time_s: not a finite time", "times_s");
    for (std::size_t c = 0; c < carried; ++c) {
      const float v = request.values(static_cast<int>(r * carried + c));
      if (std::isinf(v))
        return Status::InvalidArgument(line + ": column " + request.columns(static_cast<int>(c)) +
                                           ": not a finite number (NaN marks a missing sample)",
                                       "values");
      rows.values[r * width + target[c]] = v;
    }
  }
  rows.column_names = std::move(table_columns);
  return rows;
}

}  // namespace

v1::DataExtent ExtentOf(const core::Experiment& experiment) {
  v1::DataExtent out;
  out.set_live(true);
  out.set_until_s(core::RecordSpan(experiment).max);
  out.set_rows(experiment.sensors.empty() ? 0 : static_cast<std::int64_t>(experiment.sensors[0].series.times_s.size()));
  return out;
}

double LatestTimeAsked(const v1::Envelope& request, const v1::Envelope& answer) {
  if (answer.has_probe_reply()) return answer.probe_reply().time_s();
  if (request.has_visibility_request()) return request.visibility_request().time_s();
  if (answer.has_dose_reply()) {
    const auto& steps = answer.dose_reply().steps();
    return steps.empty() ? 0 : steps.rbegin()->time_s();
  }
  if (answer.has_sweep_reply() && !answer.sweep_reply().departures().empty()) {
    const v1::SweepRequest& sweep = request.sweep_request();
    double length = 0;
    for (int i = 1; i < sweep.waypoints_size(); ++i) {
      const auto &a = sweep.waypoints(i - 1).position_m(), &b = sweep.waypoints(i).position_m();
      length += std::hypot(b.x() - a.x(), b.y() - a.y(), b.z() - a.z());
    }
    const double walk_s = sweep.speed_m_s() > 0 ? length / sweep.speed_m_s() : 0;
    return answer.sweep_reply().departures().rbegin()->start_s() + walk_s;
  }
  return 0;
}

v1::Envelope AnswerCreateLive(const v1::CreateLiveRequest& request, store::ExperimentStore& store,
                              const std::filesystem::path& scratch_parent, LiveBook& book) {
  double window = request.late_window_s();
  if (!std::isfinite(window) || window < 0 || window > kMaxLateWindowS)
    return Error(Status::InvalidArgument("late_window_s must be between 0 and " + std::to_string(int(kMaxLateWindowS)) +
                                         " s (0: the default, " + std::to_string(int(kDefaultLateWindowS)) + " s)"),
                 "late_window_s");
  if (window == 0) window = kDefaultLateWindowS;
  if (request.experiment_toml().empty())
    return Error(Status::InvalidArgument("experiment.toml is empty"), "experiment_toml");
  if (request.sensors_csv().empty()) return Error(Status::InvalidArgument("sensors.csv is empty"), "sensors_csv");
  auto scratch = ScratchBundle::Write(scratch_parent, request);
  if (!scratch.ok()) return proto::MakeErrorReply(0, scratch.status());
  std::vector<std::string> signals(request.signals().begin(), request.signals().end());
  auto experiment = import::ReadBundleHeader(scratch->dir(), signals, "signals");
  if (!experiment.ok()) return proto::MakeErrorReply(0, InRequestTerms(experiment.status(), scratch->dir()));
  Status stored = store.CreateLive(*experiment, window);
  if (stored.code() == StatusCode::kAlreadyExists)
    return Error(Status::AlreadyExists("experiment '" + experiment->info.name +
                                       "' already exists: a live experiment needs a name of its own"),
                 "experiment_toml");
  if (!stored.ok()) return proto::MakeErrorReply(0, stored);
  book.Created(experiment->info.name);
  v1::Envelope reply;
  auto* out = reply.mutable_create_live_reply();
  out->set_experiment(experiment->info.name);
  out->set_sensor_count(static_cast<int>(experiment->sensors.size()));
  out->set_late_window_s(window);
  return reply;
}

v1::Envelope AnswerAppendRows(const v1::AppendRowsRequest& request, LiveBook& book) {
  if (request.experiment().empty())
    return Error(Status::InvalidArgument("the request names no experiment"), "experiment");
  auto table = TableOf(request.table());
  if (!table.ok()) return proto::MakeErrorReply(0, table.status());
  auto columns = book.Columns(request.experiment(), *table);
  if (!columns.ok()) {
    if (columns.status().code() == StatusCode::kNotFound)
      return Error(Status::NotFound("no experiment named '" + request.experiment() + "'"), "experiment");
    return proto::MakeErrorReply(0, columns.status().WithField("experiment"));
  }
  auto rows = FullRows(request, *table, std::move(columns).value());
  if (!rows.ok()) return proto::MakeErrorReply(0, rows.status());
  auto appended = book.Append(request.experiment(), *rows);
  if (!appended.ok()) {
    const Status& e = appended.status();
    if (!e.field().empty()) return proto::MakeErrorReply(0, e);
    const bool about_time = e.message().find("column time_s") != std::string::npos;
    return Error(e, e.code() == StatusCode::kInvalidArgument ? (about_time ? "times_s" : "values") : "");
  }
  v1::Envelope reply;
  auto* out = reply.mutable_append_rows_reply();
  out->set_appended(appended->appended);
  out->set_duplicates(appended->duplicates);
  out->set_until_s(appended->table.until_s);
  out->set_rows(appended->table.rows);
  return reply;
}

v1::Envelope AnswerCloseLive(const v1::CloseLiveRequest& request, LiveBook& book) {
  if (request.experiment().empty())
    return Error(Status::InvalidArgument("the request names no experiment"), "experiment");
  auto closed = book.Close(request.experiment());
  if (!closed.ok()) {
    if (closed.status().code() == StatusCode::kNotFound)
      return Error(Status::NotFound("no experiment named '" + request.experiment() + "'"), "experiment");
    return proto::MakeErrorReply(0, closed.status().WithField("experiment"));
  }
  v1::Envelope reply;
  auto* out = reply.mutable_close_live_reply();
  out->set_experiment(closed->stored.name);
  out->set_reading_rows(closed->reading_rows);
  out->set_signal_rows(closed->signal_rows);
  out->set_start_time_s(closed->stored.start_time_s);
  out->set_end_time_s(closed->stored.end_time_s);
  return reply;
}

}  // namespace ts::service
