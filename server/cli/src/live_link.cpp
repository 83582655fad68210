#include "live_link.h"

#include <algorithm>
#include <thread>

#include "text_format.h"

namespace ts::cli {

template <typename T>
Result<T> LiveLink::Retrying(const std::function<Result<T>(client::Client&)>& call) {
  while (true) {
    auto c = source_.Connection();
    if (!c.ok()) {
      if (!retry_ || c.status().code() != StatusCode::kUnavailable) return c.status();
      Wait(c.status());
      continue;
    }
    auto result = call(**c);
    if (result.ok() || !retry_ || result.status().code() != StatusCode::kUnavailable) {
      if (result.ok() && next_wait_.count() > 0)
        err_ << "tunnelsight: reconnected to " << source_.server().text << "\n";
      next_wait_ = std::chrono::milliseconds(0);
      return result.ok() ? std::move(result) : Result<T>(source_.Failure(result.status()));
    }
    // The connection broke: a new one next time, and the request again.
    source_.Disconnect();
    Wait(source_.Failure(result.status()));
  }
}

void LiveLink::Wait(const Status& why) {
  next_wait_ = next_wait_.count() == 0 ? back_off_.first : std::min(next_wait_ * 2, back_off_.longest);
  err_ << "tunnelsight: " << why.message() << "; retrying in "
       << Fixed(static_cast<double>(next_wait_.count()) / 1000.0, 2) << " s\n"
       << std::flush;
  std::this_thread::sleep_for(next_wait_);
}

Result<client::CreateLiveResult> LiveLink::Create(const client::CreateLiveRequest& request) {
  return Retrying<client::CreateLiveResult>([&](client::Client& c) { return c.CreateLive(request); });
}

Result<client::ExperimentMetadata> LiveLink::Metadata(const std::string& experiment) {
  return Retrying<client::ExperimentMetadata>([&](client::Client& c) { return c.GetMetadata(experiment); });
}

Result<client::AppendRowsResult> LiveLink::Append(const client::AppendRowsRequest& batch) {
  return Retrying<client::AppendRowsResult>([&](client::Client& c) { return c.AppendRows(batch); });
}

Result<client::CloseLiveResult> LiveLink::Close(const std::string& experiment) {
  return Retrying<client::CloseLiveResult>([&](client::Client& c) { return c.CloseLive(experiment); });
}

}  // namespace ts::cli
