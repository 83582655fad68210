#include "ts/work/direct_lanes.h"

#include <atomic>
#include <utility>

namespace ts::work {
namespace {

class DirectLane final : public Lane {
 public:
  explicit DirectLane(std::function<void(Task)> post) : post_(std::move(post)) {}

  void Post(Task run, Task dropped) override {
    if (cancelled_.load()) {
      if (dropped) dropped();
      return;
    }
    post_(std::move(run));
  }
  void Cancel() override { cancelled_.store(true); }

 private:
  std::function<void(Task)> post_;
  std::atomic<bool> cancelled_{false};
};

}  // namespace

LaneFactory DirectLanes(std::function<void(Task)> post) {
  return [post = std::move(post)] { return std::make_shared<DirectLane>(post); };
}

}  // namespace ts::work
