// Timing for the benchmarks: one warm-up call, then repeats until both a minimum count and a time
// budget are reached (or a maximum count), reporting the median and the minimum. What is measured
// is the calling thread's CPU time (user + system, page faults included): on a shared machine the
// wall clock also counts the time other processes hold the core, which is not this code's cost.
// The median is the figure quoted; the minimum shows the floor; the wall-clock median is kept too.
// Single-threaded; the callable runs on the calling thread.
#pragma once

#include <time.h>

#include <algorithm>
#include <chrono>
#include <vector>

namespace ts::bench {

struct Timing {
  double median_s = 0;  // thread CPU time
  double min_s = 0;
  double wall_median_s = 0;
  int repeats = 0;
};

struct TimingBudget {
  int min_repeats = 5;
  int max_repeats = 51;
  double budget_s = 0.4;  // keep repeating until this much time was spent (after min_repeats)
};

// The median of a non-empty list.
double Median(std::vector<double> v);
// The calling thread's CPU time in seconds.
double ThreadCpuSeconds();

template <typename F>
Timing TimeIt(F&& f, const TimingBudget& budget = {}) {
  using Clock = std::chrono::steady_clock;
  const double warm0 = ThreadCpuSeconds();
  f();
  const double warm_s = ThreadCpuSeconds() - warm0;
  // Slow calls (over a second) get three repeats: the median of three still discards one outlier.
  const int min_repeats = warm_s > 1.0 ? 3 : budget.min_repeats;
  std::vector<double> cpu, wall;
  double spent = 0;
  while (static_cast<int>(cpu.size()) < min_repeats ||
         (spent < budget.budget_s && static_cast<int>(cpu.size()) < budget.max_repeats)) {
    const auto w0 = Clock::now();
    const double c0 = ThreadCpuSeconds();
    f();
    const double c = ThreadCpuSeconds() - c0;
    wall.push_back(std::chrono::duration<double>(Clock::now() - w0).count());
    cpu.push_back(c);
    spent += c;
  }
  return {Median(cpu), *std::min_element(cpu.begin(), cpu.end()), Median(wall), static_cast<int>(cpu.size())};
}

}  // namespace ts::bench
