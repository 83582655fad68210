#include "site_sums.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__)
#define TS_SITE_SUMS_AVX2 1
#include <immintrin.h>
#endif

namespace ts::core::internal {
namespace {

constexpr double kFloorD2 = kAtSiteM * kAtSiteM;

// ---- plain loops: the reference, and the path on every other processor

// kCubic true: weight * r^3; false: weight * r.
template <bool kCubic>
void AddKernelSumsPlain(const SiteArrays& s, const PointBlock& q, double* acc) {
  for (std::size_t i = 0; i < s.n; ++i) {
    const double sx = s.x[i], sy = s.y[i], sz = s.z[i], sw = s.weight[i];
    for (int b = 0; b < kBlock; ++b) {
      const double dx = q.x[b] - sx, dy = q.y[b] - sy, dz = q.z[b] - sz;
      const double r2 = dx * dx + dy * dy + dz * dz;
      acc[b] += (kCubic ? sw * r2 : sw) * std::sqrt(r2);
    }
  }
}

template <int kPower>
double InversePower(double d2) {
  static_assert(kPower >= 1 && kPower <= 4);
  if constexpr (kPower == 1) {
    return 1.0 / std::sqrt(d2);
  } else if constexpr (kPower == 2) {
    return 1.0 / d2;
  } else if constexpr (kPower == 3) {
    return 1.0 / (d2 * std::sqrt(d2));
  } else {
    return 1.0 / (d2 * d2);
  }
}

// kPower 0 stands for any power, through std::pow.
template <int kPower>
void InverseDistanceSumsPlain(const SiteArrays& s, double power, const PointBlock& q, double* sum_w,
                              double* sum_wv, double* min_d2) {
  [[maybe_unused]] const double exponent = -0.5 * power;
  for (std::size_t i = 0; i < s.n; ++i) {
    const double sx = s.x[i], sy = s.y[i], sz = s.z[i], sv = s.weight[i];
    for (int b = 0; b < kBlock; ++b) {
      const double dx = q.x[b] - sx, dy = q.y[b] - sy, dz = q.z[b] - sz;
      const double d2 = dx * dx + dy * dy + dz * dz;
      min_d2[b] = std::min(min_d2[b], d2);
      const double floored = std::max(d2, kFloorD2);
      double w;
      if constexpr (kPower == 0) {
        w = std::pow(floored, exponent);
      } else {
        w = InversePower<kPower>(floored);
      }
      sum_w[b] += w;
      sum_wv[b] += w * sv;
    }
  }
}

#ifdef TS_SITE_SUMS_AVX2

bool HaveAvx2Fma() {
  static const bool have = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return have;
}

[[gnu::target("avx2,fma")]] inline __m256d SquaredDistance(__m256d qx, __m256d qy, __m256d qz, __m256d sx,
                                                           __m256d sy, __m256d sz) {
  const __m256d dx = _mm256_sub_pd(qx, sx), dy = _mm256_sub_pd(qy, sy), dz = _mm256_sub_pd(qz, sz);
  return _mm256_fmadd_pd(dx, dx, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dz, dz)));
}

// Two groups of four points per pass, so that two independent chains hide the sqrt latency.
template <bool kCubic>
[[gnu::target("avx2,fma")]] void AddKernelSumsAvx2(const SiteArrays& s, const PointBlock& q, double* acc) {
  for (int b = 0; b < kBlock; b += 8) {
    const __m256d ax = _mm256_load_pd(&q.x[b]), ay = _mm256_load_pd(&q.y[b]), az = _mm256_load_pd(&q.z[b]);
    const __m256d bx = _mm256_load_pd(&q.x[b + 4]), by = _mm256_load_pd(&q.y[b + 4]),
                  bz = _mm256_load_pd(&q.z[b + 4]);
    __m256d sum_a = _mm256_setzero_pd(), sum_b = _mm256_setzero_pd();
    for (std::size_t i = 0; i < s.n; ++i) {
      const __m256d sx = _mm256_broadcast_sd(s.x + i), sy = _mm256_broadcast_sd(s.y + i),
                    sz = _mm256_broadcast_sd(s.z + i), sw = _mm256_broadcast_sd(s.weight + i);
      const __m256d ra = SquaredDistance(ax, ay, az, sx, sy, sz);
      const __m256d rb = SquaredDistance(bx, by, bz, sx, sy, sz);
      if constexpr (kCubic) {
        sum_a = _mm256_fmadd_pd(_mm256_mul_pd(sw, ra), _mm256_sqrt_pd(ra), sum_a);
        sum_b = _mm256_fmadd_pd(_mm256_mul_pd(sw, rb), _mm256_sqrt_pd(rb), sum_b);
      } else {
        sum_a = _mm256_fmadd_pd(sw, _mm256_sqrt_pd(ra), sum_a);
        sum_b = _mm256_fmadd_pd(sw, _mm256_sqrt_pd(rb), sum_b);
      }
    }
    _mm256_storeu_pd(acc + b, _mm256_add_pd(_mm256_loadu_pd(acc + b), sum_a));
    _mm256_storeu_pd(acc + b + 4, _mm256_add_pd(_mm256_loadu_pd(acc + b + 4), sum_b));
  }
}

template <int kPower>
[[gnu::target("avx2,fma")]] inline __m256d InversePowerAvx2(__m256d d2) {
  static_assert(kPower >= 1 && kPower <= 4);
  const __m256d one = _mm256_set1_pd(1.0);
  if constexpr (kPower == 1) {
    return _mm256_div_pd(one, _mm256_sqrt_pd(d2));
  } else if constexpr (kPower == 2) {
    return _mm256_div_pd(one, d2);
  } else if constexpr (kPower == 3) {
    return _mm256_div_pd(one, _mm256_mul_pd(d2, _mm256_sqrt_pd(d2)));
  } else {
    return _mm256_div_pd(one, _mm256_mul_pd(d2, d2));
  }
}

template <int kPower>
[[gnu::target("avx2,fma")]] void InverseDistanceSumsAvx2(const SiteArrays& s, const PointBlock& q,
                                                         double* sum_w, double* sum_wv, double* min_d2) {
  const __m256d floor = _mm256_set1_pd(kFloorD2);
  for (int b = 0; b < kBlock; b += 4) {
    const __m256d qx = _mm256_load_pd(&q.x[b]), qy = _mm256_load_pd(&q.y[b]), qz = _mm256_load_pd(&q.z[b]);
    __m256d w_sum = _mm256_loadu_pd(sum_w + b), wv_sum = _mm256_loadu_pd(sum_wv + b),
            nearest = _mm256_loadu_pd(min_d2 + b);
    for (std::size_t i = 0; i < s.n; ++i) {
      const __m256d d2 = SquaredDistance(qx, qy, qz, _mm256_broadcast_sd(s.x + i), _mm256_broadcast_sd(s.y + i),
                                         _mm256_broadcast_sd(s.z + i));
      nearest = _mm256_min_pd(nearest, d2);
      const __m256d w = InversePowerAvx2<kPower>(_mm256_max_pd(d2, floor));
      w_sum = _mm256_add_pd(w_sum, w);
      wv_sum = _mm256_fmadd_pd(w, _mm256_broadcast_sd(s.weight + i), wv_sum);
    }
    _mm256_storeu_pd(sum_w + b, w_sum);
    _mm256_storeu_pd(sum_wv + b, wv_sum);
    _mm256_storeu_pd(min_d2 + b, nearest);
  }
}

#endif  // TS_SITE_SUMS_AVX2

template <int kPower>
void InverseDistanceSumsFor(const SiteArrays& s, double power, const PointBlock& q, double* sum_w,
                            double* sum_wv, double* min_d2) {
#ifdef TS_SITE_SUMS_AVX2
  if (HaveAvx2Fma()) return InverseDistanceSumsAvx2<kPower>(s, q, sum_w, sum_wv, min_d2);
#endif
  InverseDistanceSumsPlain<kPower>(s, power, q, sum_w, sum_wv, min_d2);
}

}  // namespace

void AddCubicSums(const SiteArrays& sites, const PointBlock& q, double* acc) {
#ifdef TS_SITE_SUMS_AVX2
  if (HaveAvx2Fma()) return AddKernelSumsAvx2<true>(sites, q, acc);
#endif
  AddKernelSumsPlain<true>(sites, q, acc);
}

void AddLinearSums(const SiteArrays& sites, const PointBlock& q, double* acc) {
#ifdef TS_SITE_SUMS_AVX2
  if (HaveAvx2Fma()) return AddKernelSumsAvx2<false>(sites, q, acc);
#endif
  AddKernelSumsPlain<false>(sites, q, acc);
}

void InverseDistanceSums(const SiteArrays& sites, double power, const PointBlock& q, double* sum_w,
                         double* sum_wv, double* min_d2) {
  std::fill_n(sum_w, kBlock, 0.0);
  std::fill_n(sum_wv, kBlock, 0.0);
  std::fill_n(min_d2, kBlock, std::numeric_limits<double>::infinity());
  if (power == 1.0) return InverseDistanceSumsFor<1>(sites, power, q, sum_w, sum_wv, min_d2);
  if (power == 2.0) return InverseDistanceSumsFor<2>(sites, power, q, sum_w, sum_wv, min_d2);
  if (power == 3.0) return InverseDistanceSumsFor<3>(sites, power, q, sum_w, sum_wv, min_d2);
  if (power == 4.0) return InverseDistanceSumsFor<4>(sites, power, q, sum_w, sum_wv, min_d2);
  InverseDistanceSumsPlain<0>(sites, power, q, sum_w, sum_wv, min_d2);
}

}  // namespace ts::core::internal
