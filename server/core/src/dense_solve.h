// A dense linear solver (private to ts::core): LU factorisation with partial (row) pivoting, for
// the small saddle-point systems of the RBF method. O(n^3 / 3) time, no allocation beyond its
// arguments, thread-safe (no shared state).
#pragma once

#include <span>

#include "ts/status.h"

namespace ts::core::internal {

// Solves a x = b for the n x n row-major matrix `a` (n = b.size()). On return `a` holds its LU
// factors and `b` holds x. kInternal when a pivot falls below n * epsilon * max|a| (a numerically
// singular matrix); `b` is then unspecified. REQUIRES: a.size() == b.size() * b.size().
Status SolveDenseInPlace(std::span<double> a, std::span<double> b);

}  // namespace ts::core::internal
