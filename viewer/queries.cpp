#include "queries.h"

namespace ts::viewer {

QueryWorker::QueryWorker(std::string host, std::uint16_t port, client::TlsOptions tls)
    : host_(std::move(host)), port_(port), tls_(std::move(tls)), thread_([this] { Run(); }) {}

QueryWorker::~QueryWorker() {
  {
    ts::MutexLock lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

template <typename Request>
std::uint64_t QueryWorker::Post(std::optional<Request>& slot, std::uint64_t& serial, Request request) {
  std::uint64_t posted = 0;
  {
    ts::MutexLock lock(mutex_);
    slot = std::move(request);
    posted = ++serial;
  }
  changed_.notify_all();
  return posted;
}

std::uint64_t QueryWorker::AskVisibility(client::VisibilityRequest request, ClickProbe probe) {
  return Post(next_visibility_, visibility_serial_, std::make_pair(std::move(request), std::move(probe)));
}

std::uint64_t QueryWorker::AskDose(client::DoseRequest request) {
  return Post(next_dose_, dose_serial_, std::move(request));
}

std::optional<VisibilityAnswer> QueryWorker::visibility() const {
  ts::MutexLock lock(mutex_);
  return visibility_;
}

std::optional<DoseAnswer> QueryWorker::dose() const {
  ts::MutexLock lock(mutex_);
  return dose_;
}

bool QueryWorker::dose_pending() const {
  ts::MutexLock lock(mutex_);
  return next_dose_.has_value() || dose_running_;
}

std::optional<VisibilityAnswer> QueryWorker::WaitForVisibility(std::uint64_t serial,
                                                               std::chrono::milliseconds timeout) const {
  ts::MutexLock lock(mutex_);
  changed_.wait_for(lock, timeout, [&]() REQUIRES(mutex_) { return visibility_ && visibility_->serial >= serial; });
  if (visibility_ && visibility_->serial >= serial) return visibility_;
  return std::nullopt;
}

Status QueryWorker::EnsureConnected(std::unique_ptr<client::Client>& client) const {
  if (client) return Status::Ok();
  client::ConnectOptions options;
  options.client_name = "tunnelsight-viewer queries";
  options.tls = tls_;
  auto connected = client::Client::Connect(host_, port_, options);
  if (!connected.ok()) return connected.status();
  client = std::move(*connected);
  return Status::Ok();
}

void QueryWorker::Run() {
  std::unique_ptr<client::Client> client;
  ts::MutexLock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&]() REQUIRES(mutex_) { return stop_ || next_visibility_ || next_dose_; });
    if (stop_) return;
    // A click is answered before a walk's dose: someone is waiting to see it.
    if (next_visibility_) {
      auto [request, probe] = std::move(*next_visibility_);
      next_visibility_.reset();
      const std::uint64_t serial = visibility_serial_;
      lock.unlock();
      VisibilityAnswer answer{serial, request, EnsureConnected(client), {}, {}, {}, {}};
      if (answer.status.ok()) {
        auto result = client->Visibility(request);
        answer.status = result.status();
        if (result.ok()) answer.result = *result;
        if (answer.status.code() == StatusCode::kUnavailable) client.reset();
      }
      if (answer.status.ok() && !probe.fields.empty()) {
        answer.probe_point_m = ClickProbePoint(request.from_m, request.direction, answer.result.end_m, probe.section);
        client::ProbeRequest asked;
        asked.experiment = request.experiment;
        asked.time_s = request.time_s;
        asked.fields = probe.fields;
        asked.points = {answer.probe_point_m};
        asked.method = request.method;
        auto got = client->Probe(asked);
        answer.probe_status = got.status();
        if (got.ok()) answer.probe = std::move(*got);
        if (got.status().code() == StatusCode::kUnavailable) client.reset();
      }
      lock.lock();
      visibility_ = std::move(answer);
    } else {
      client::DoseRequest request = std::move(*next_dose_);
      next_dose_.reset();
      dose_running_ = true;
      const std::uint64_t serial = dose_serial_;
      lock.unlock();
      DoseAnswer answer{serial, request.waypoints.size(), EnsureConnected(client), {}, {}, {}};
      if (answer.status.ok()) {
        auto result = client->Dose(request);
        answer.status = result.status();
        if (result.ok()) {
          answer.totals = result->totals;
          answer.fed_1 = result->fed_1;
          answer.band = result->band;
        }
        if (answer.status.code() == StatusCode::kUnavailable) client.reset();
      }
      lock.lock();
      dose_running_ = false;
      dose_ = std::move(answer);
    }
    changed_.notify_all();
  }
}

}  // namespace ts::viewer
