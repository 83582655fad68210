// Evaluation in fixed-size blocks of points (private to ts::core): the scattered-data kernels loop
// over sites outside and over a block's points inside, which keeps the inner loop free of
// dependencies and lets it use vector instructions. These drivers feed a method's block evaluator
// from a span of points or from a grid (in the grid's index order) without per-point allocation.
// Header-only templates; thread-safe as long as the evaluator is.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>

#include "interpolation_input.h"
#include "ts/core/grid.h"

namespace ts::core::internal {

inline constexpr int kBlock = 64;

// Up to kBlock points; entries from `count` to kBlock repeat the last point (finite padding).
struct PointBlock {
  alignas(32) std::array<double, kBlock> x{}, y{}, z{};
  int count = 0;

  void Pad() {
    for (int b = count; b < kBlock; ++b) {
      x[b] = x[count - 1];
      y[b] = y[count - 1];
      z[b] = z[count - 1];
    }
  }
};

// Calls eval(const PointBlock&, double* values) for consecutive blocks of `points`; eval writes one
// value per point of the block (it may write all kBlock). Results land in out[0 .. points.size()).
template <typename Eval>
void EvaluatePointBlocks(std::span<const Vec3> points, Eval&& eval, double* out) {
  PointBlock block;
  std::array<double, kBlock> values{};
  for (std::size_t start = 0; start < points.size(); start += kBlock) {
    block.count = static_cast<int>(std::min<std::size_t>(kBlock, points.size() - start));
    for (int b = 0; b < block.count; ++b) {
      block.x[b] = points[start + b].x;
      block.y[b] = points[start + b].y;
      block.z[b] = points[start + b].z;
    }
    block.Pad();
    eval(block, values.data());
    std::copy_n(values.begin(), block.count, out + start);
  }
}

// As EvaluatePointBlocks over every point of `grid`, in index order, into out[0 .. grid.size()),
// converted with ToFieldValue.
template <typename Eval>
void EvaluateGridBlocks(const GridSpec& grid, Eval&& eval, float* out) {
  const std::size_t n = grid.size();
  PointBlock block;
  std::array<double, kBlock> values{};
  int i = 0, j = 0, k = 0;
  for (std::size_t start = 0; start < n; start += kBlock) {
    block.count = static_cast<int>(std::min<std::size_t>(kBlock, n - start));
    for (int b = 0; b < block.count; ++b) {
      const Vec3 p = grid.Point(i, j, k);
      block.x[b] = p.x;
      block.y[b] = p.y;
      block.z[b] = p.z;
      // z innermost, x outermost: the order of GridSpec::Index.
      if (++k == grid.nz) {
        k = 0;
        if (++j == grid.ny) {
          j = 0;
          ++i;
        }
      }
    }
    block.Pad();
    eval(block, values.data());
    for (int b = 0; b < block.count; ++b) out[start + b] = ToFieldValue(values[b]);
  }
}

}  // namespace ts::core::internal
