#include "keyframe_fetcher.h"

#include <algorithm>
#include <exception>

#include "convert.h"

namespace ts::viewer {
namespace {

// How long to wait before trying again after a failure: the server may be restarting.
constexpr std::chrono::milliseconds kRetryPause{1000};

}  // namespace

KeyframeFetcher::KeyframeFetcher(std::string host, std::uint16_t port, client::ExperimentMetadata metadata)
    : host_(std::move(host)), port_(port), metadata_(std::move(metadata)), thread_([this] { Run(); }) {}

KeyframeFetcher::~KeyframeFetcher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void KeyframeFetcher::Want(std::vector<double> times_s) {
  {
    std::lock_guard lock(mutex_);
    if (times_s == wanted_) return;
    wanted_ = std::move(times_s);
    for (auto it = frames_.begin(); it != frames_.end();) {
      const bool keep = std::find(wanted_.begin(), wanted_.end(), it->first) != wanted_.end();
      it = keep ? std::next(it) : frames_.erase(it);
    }
  }
  changed_.notify_all();
}

std::shared_ptr<const render::TemperatureGrid> KeyframeFetcher::Get(double time_s) const {
  std::lock_guard lock(mutex_);
  auto it = frames_.find(time_s);
  return it == frames_.end() ? nullptr : it->second;
}

Status KeyframeFetcher::WaitFor(const std::vector<double>& times_s, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  const std::uint64_t failures_before = failures_;
  auto all_here = [&] {
    return std::all_of(times_s.begin(), times_s.end(), [&](double t) { return frames_.count(t) > 0; });
  };
  const bool done = changed_.wait_for(lock, timeout, [&] { return all_here() || failures_ != failures_before; });
  if (all_here()) return Status::Ok();
  if (done) return Status::Unavailable(last_error_);
  return Status::Unavailable("no keyframes from " + host_ + ":" + std::to_string(port_) + " within " +
                             std::to_string(timeout.count()) + " ms");
}

std::string KeyframeFetcher::last_error() const {
  std::lock_guard lock(mutex_);
  return last_error_;
}

bool KeyframeFetcher::NextMissing(double* time_s) const {
  for (double t : wanted_) {
    if (frames_.count(t) == 0) {
      *time_s = t;
      return true;
    }
  }
  return false;
}

void KeyframeFetcher::Run() {
  std::unique_ptr<client::Client> client;
  std::unique_lock lock(mutex_);
  while (!stop_) {
    double time_s = 0;
    if (!NextMissing(&time_s)) {
      changed_.wait(lock);
      continue;
    }
    lock.unlock();
    Status failure;
    std::shared_ptr<const render::TemperatureGrid> grid;
    // The fetch thread is a boundary: nothing may escape it.
    try {
      if (client == nullptr) {
        auto connected = client::Client::Connect(host_, port_);
        if (connected.ok()) {
          client = std::move(*connected);
        } else {
          failure = connected.status();
        }
      }
      if (client != nullptr) {
        auto frame = client->GetFrame(KeyframeRequest(metadata_, time_s));
        if (!frame.ok()) {
          failure = frame.status();
          if (failure.code() == StatusCode::kUnavailable) client.reset();  // the connection is gone
        } else if (auto converted = ToTemperatureGrid(*frame); converted.ok()) {
          // Keyed by the time asked for: the frame's own time_s may be rounded on the wire.
          grid = std::make_shared<const render::TemperatureGrid>(std::move(*converted));
        } else {
          failure = converted.status();
        }
      }
    } catch (const std::exception& e) {
      failure = Status::Internal(std::string("fetching a keyframe: ") + e.what());
      client.reset();
    }
    lock.lock();
    if (grid != nullptr) {
      if (std::find(wanted_.begin(), wanted_.end(), time_s) != wanted_.end()) frames_[time_s] = grid;
      last_error_.clear();
    } else {
      last_error_ = "keyframe at t = " + std::to_string(time_s) + " s: " + failure.ToString();
      ++failures_;
    }
    changed_.notify_all();
    if (grid == nullptr) changed_.wait_for(lock, kRetryPause, [this] { return stop_; });
  }
}

}  // namespace ts::viewer
