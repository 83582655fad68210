// One kind of question to the server asked on a background thread with its own Client, so that
// drawing never waits: the render thread posts a request and reads the newest answer when it is
// there; a request posted while another waits to start replaces it (only the newest matters: the
// plane or time moved on, the user clicked again). Answers are shared and immutable, so a large one
// (a front is megabytes) is read every frame without a copy. The difference section, the x–t panel
// and a point's history each have one.
//
// Thread-safety: every method may be called from any thread.
// Failure: a failed connect or query is the answer's Status (a server without the request answers
// its unknown-request error); the connection is made again after a broken one.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "ts/client/client.h"
#include "ts/mutex.h"
#include "ts/status.h"

namespace ts::viewer {

template <typename Request, typename Reply>
struct AskedAnswer {
  std::uint64_t serial = 0;  // 1 for the first request, counting up
  Request request;
  Status status;  // OK: result holds the server's answer
  Reply result;
};

template <typename Request, typename Reply>
class LatestAsker {
 public:
  using Answer = AskedAnswer<Request, Reply>;
  using Ask = Result<Reply> (client::Client::*)(const Request&);

  // `client_name` for the server's logs; `ask` the Client call that answers a Request.
  LatestAsker(std::string host, std::uint16_t port, client::TlsOptions tls, std::string client_name, Ask ask)
      : host_(std::move(host)),
        port_(port),
        tls_(std::move(tls)),
        client_name_(std::move(client_name)),
        ask_(ask),
        thread_([this] { Run(); }) {}
  ~LatestAsker() {  // stops and joins the thread; a query in flight is finished first
    {
      ts::MutexLock lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  LatestAsker(const LatestAsker&) = delete;
  LatestAsker& operator=(const LatestAsker&) = delete;

  // The serial the answer will carry.
  std::uint64_t Post(Request request) {
    std::uint64_t posted = 0;
    {
      ts::MutexLock lock(mutex_);
      next_ = std::move(request);
      posted = ++serial_;
    }
    changed_.notify_all();
    return posted;
  }
  // The newest answer (null: none yet).
  std::shared_ptr<const Answer> latest() const {
    ts::MutexLock lock(mutex_);
    return answer_;
  }
  // Waits until the answer with `serial` (or a later one) is there; null after `timeout`.
  std::shared_ptr<const Answer> WaitFor(std::uint64_t serial, std::chrono::milliseconds timeout) const {
    ts::MutexLock lock(mutex_);
    changed_.wait_for(lock, timeout, [&]() REQUIRES(mutex_) { return answer_ && answer_->serial >= serial; });
    return answer_ && answer_->serial >= serial ? answer_ : nullptr;
  }

 private:
  void Run() {
    std::unique_ptr<client::Client> client;
    ts::MutexLock lock(mutex_);
    while (true) {
      changed_.wait(lock, [&]() REQUIRES(mutex_) { return stop_ || next_.has_value(); });
      if (stop_) return;
      auto answer = std::make_shared<Answer>();
      answer->request = std::move(*next_);
      next_.reset();
      answer->serial = serial_;
      lock.unlock();
      answer->status = Connect(client);
      if (answer->status.ok()) {
        auto result = ((*client).*ask_)(answer->request);
        answer->status = result.status();
        if (result.ok()) answer->result = std::move(*result);
        if (answer->status.code() == StatusCode::kUnavailable) client.reset();
      }
      lock.lock();
      answer_ = std::move(answer);
      changed_.notify_all();
    }
  }
  Status Connect(std::unique_ptr<client::Client>& client) const {
    if (client) return Status::Ok();
    client::ConnectOptions options;
    options.client_name = client_name_;
    options.tls = tls_;
    auto connected = client::Client::Connect(host_, port_, options);
    if (!connected.ok()) return connected.status();
    client = std::move(*connected);
    return Status::Ok();
  }

  const std::string host_;
  const std::uint16_t port_;
  const client::TlsOptions tls_;
  const std::string client_name_;
  const Ask ask_;

  mutable ts::Mutex mutex_;
  mutable ts::CondVar changed_;
  std::optional<Request> next_ GUARDED_BY(mutex_);
  std::uint64_t serial_ GUARDED_BY(mutex_) = 0;  // of the newest request
  std::shared_ptr<const Answer> answer_ GUARDED_BY(mutex_);
  bool stop_ GUARDED_BY(mutex_) = false;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace ts::viewer
