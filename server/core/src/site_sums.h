// The inner sums of the scattered-data methods (private to ts::core), over every site for one block
// of query points: the linear and cubic kernel sums of the RBF and the inverse-distance sums of
// Shepard's method. On x86-64 processors with AVX2 and FMA (checked once at run time) they use 4-wide vector
// instructions; elsewhere a plain loop gives the same sums to rounding. O(sites x kBlock) per call,
// no allocation, thread-safe.
#pragma once

#include <cstddef>

#include "point_blocks.h"

namespace ts::core::internal {

// Sites as parallel arrays of n entries: position and one weight (RBF coefficient or IDW value).
struct SiteArrays {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* weight = nullptr;
  std::size_t n = 0;
};

// acc[b] += sum over sites of weight * |q_b - site|^3, for every b < kBlock.
void AddCubicSums(const SiteArrays& sites, const PointBlock& q, double* acc);
// acc[b] += sum over sites of weight * |q_b - site|, for every b < kBlock.
void AddLinearSums(const SiteArrays& sites, const PointBlock& q, double* acc);

// For every b < kBlock, with d the distance from q_b to a site floored at kAtSiteM:
// sum_w[b] = sum of d^-power, sum_wv[b] = sum of d^-power * weight, and min_d2[b] = the smallest
// squared distance (not floored). REQUIRES: 0 < power <= 16 (integer powers 1..4 are fastest).
void InverseDistanceSums(const SiteArrays& sites, double power, const PointBlock& q, double* sum_w,
                         double* sum_wv, double* min_d2);

}  // namespace ts::core::internal
