#include "xt_queries.h"

#include <utility>

namespace ts::viewer {

AnalysisWorker::AnalysisWorker(std::string host, std::uint16_t port, client::TlsOptions tls)
    : host_(std::move(host)), port_(port), tls_(std::move(tls)), thread_([this] { Run(); }) {}

AnalysisWorker::~AnalysisWorker() {
  {
    ts::MutexLock lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

std::uint64_t AnalysisWorker::AskFront(client::FrontRequest request) {
  std::uint64_t posted = 0;
  {
    ts::MutexLock lock(mutex_);
    next_front_ = std::move(request);
    posted = ++front_serial_;
  }
  changed_.notify_all();
  return posted;
}

std::uint64_t AnalysisWorker::AskHistory(client::HistoryRequest request) {
  std::uint64_t posted = 0;
  {
    ts::MutexLock lock(mutex_);
    next_history_ = std::move(request);
    posted = ++history_serial_;
  }
  changed_.notify_all();
  return posted;
}

std::shared_ptr<const FrontAnswer> AnalysisWorker::front() const {
  ts::MutexLock lock(mutex_);
  return front_;
}

std::shared_ptr<const HistoryAnswer> AnalysisWorker::history() const {
  ts::MutexLock lock(mutex_);
  return history_;
}

std::shared_ptr<const FrontAnswer> AnalysisWorker::WaitForFront(std::uint64_t serial,
                                                                std::chrono::milliseconds timeout) const {
  ts::MutexLock lock(mutex_);
  changed_.wait_for(lock, timeout, [&]() REQUIRES(mutex_) { return front_ && front_->serial >= serial; });
  return front_ && front_->serial >= serial ? front_ : nullptr;
}

std::shared_ptr<const HistoryAnswer> AnalysisWorker::WaitForHistory(std::uint64_t serial,
                                                                    std::chrono::milliseconds timeout) const {
  ts::MutexLock lock(mutex_);
  changed_.wait_for(lock, timeout, [&]() REQUIRES(mutex_) { return history_ && history_->serial >= serial; });
  return history_ && history_->serial >= serial ? history_ : nullptr;
}

Status AnalysisWorker::EnsureConnected(std::unique_ptr<client::Client>& client) const {
  if (client) return Status::Ok();
  client::ConnectOptions options;
  options.client_name = "tunnelsight-viewer analysis";
  options.tls = tls_;
  auto connected = client::Client::Connect(host_, port_, options);
  if (!connected.ok()) return connected.status();
  client = std::move(*connected);
  return Status::Ok();
}

void AnalysisWorker::Run() {
  std::unique_ptr<client::Client> client;
  ts::MutexLock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&]() REQUIRES(mutex_) { return stop_ || next_front_ || next_history_; });
    if (stop_) return;
    // A point's history first: it is small, and someone just clicked for it.
    if (next_history_) {
      auto answer = std::make_shared<HistoryAnswer>();
      answer->request = std::move(*next_history_);
      next_history_.reset();
      answer->serial = history_serial_;
      lock.unlock();
      answer->status = EnsureConnected(client);
      if (answer->status.ok()) {
        auto result = client->History(answer->request);
        answer->status = result.status();
        if (result.ok()) answer->result = std::move(*result);
        if (answer->status.code() == StatusCode::kUnavailable) client.reset();
      }
      lock.lock();
      history_ = std::move(answer);
    } else {
      auto answer = std::make_shared<FrontAnswer>();
      answer->request = std::move(*next_front_);
      next_front_.reset();
      answer->serial = front_serial_;
      lock.unlock();
      answer->status = EnsureConnected(client);
      if (answer->status.ok()) {
        auto result = client->Front(answer->request);
        answer->status = result.status();
        if (result.ok()) answer->result = std::move(*result);
        if (answer->status.code() == StatusCode::kUnavailable) client.reset();
      }
      lock.lock();
      front_ = std::move(answer);
    }
    changed_.notify_all();
  }
}

}  // namespace ts::viewer
