// Lanes without a scheduler: every task goes straight to `post` (a test's hand-run task queue, a
// tool's thread pool). No fairness and no checkpoints; Cancel drops only what is posted after it.
#pragma once

#include "ts/work/lane.h"

namespace ts::work {

LaneFactory DirectLanes(std::function<void(Task)> post);

}  // namespace ts::work
