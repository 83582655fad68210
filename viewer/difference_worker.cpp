#include "difference_worker.h"

#include <utility>

namespace ts::viewer {

DifferenceWorker::DifferenceWorker(std::string host, std::uint16_t port, client::TlsOptions tls)
    : host_(std::move(host)), port_(port), tls_(std::move(tls)), thread_([this] { Run(); }) {}

DifferenceWorker::~DifferenceWorker() {
  {
    ts::MutexLock lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

std::uint64_t DifferenceWorker::Ask(client::DifferenceRequest request) {
  std::uint64_t posted = 0;
  {
    ts::MutexLock lock(mutex_);
    next_ = std::move(request);
    posted = ++serial_;
  }
  changed_.notify_all();
  return posted;
}

std::optional<DifferenceAnswer> DifferenceWorker::answer() const {
  ts::MutexLock lock(mutex_);
  return answer_;
}

std::optional<DifferenceAnswer> DifferenceWorker::WaitFor(std::uint64_t serial,
                                                          std::chrono::milliseconds timeout) const {
  ts::MutexLock lock(mutex_);
  changed_.wait_for(lock, timeout, [&]() REQUIRES(mutex_) { return answer_ && answer_->serial >= serial; });
  if (answer_ && answer_->serial >= serial) return answer_;
  return std::nullopt;
}

void DifferenceWorker::Run() {
  std::unique_ptr<client::Client> client;
  ts::MutexLock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&]() REQUIRES(mutex_) { return stop_ || next_.has_value(); });
    if (stop_) return;
    client::DifferenceRequest request = std::move(*next_);
    next_.reset();
    const std::uint64_t serial = serial_;
    lock.unlock();
    DifferenceAnswer answer{serial, request, Status::Ok(), {}};
    if (!client) {
      client::ConnectOptions options;
      options.client_name = "tunnelsight-viewer difference";
      options.tls = tls_;
      auto connected = client::Client::Connect(host_, port_, options);
      if (connected.ok()) {
        client = std::move(*connected);
      } else {
        answer.status = connected.status();
      }
    }
    if (client) {
      auto result = client->Difference(request);
      answer.status = result.status();
      if (result.ok()) answer.result = std::move(*result);
      if (answer.status.code() == StatusCode::kUnavailable) client.reset();
    }
    lock.lock();
    answer_ = std::move(answer);
    changed_.notify_all();
  }
}

}  // namespace ts::viewer
