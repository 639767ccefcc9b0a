#include "gyrolab/reduction/series/allan/kernels.h"

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <utility>

// The hot loops are compiled three times, for x86-64-v4 (AVX-512), x86-64-v3 (AVX2 + FMA) and
// the baseline, and the dynamic loader picks the best one for the CPU (GCC function
// multi-versioning through ifunc). Elsewhere the baseline build is used.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define GYROLAB_ALLAN_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GYROLAB_ALLAN_CLONES
#endif

namespace gyrolab::reduction::allan::detail {
namespace {

// Independent accumulators per loop: 16 doubles = two AVX-512 or four AVX2 registers, enough
// to hide the 3-4 cycle latency of the floating-point add chain.
constexpr std::size_t kLanes = 16;

// Sum of the lanes, pairwise.
inline double SumLanes(const double (&acc)[kLanes]) {
  double s[kLanes / 2];
  for (std::size_t k = 0; k < kLanes / 2; ++k) s[k] = acc[k] + acc[k + kLanes / 2];
  double t[kLanes / 4];
  for (std::size_t k = 0; k < kLanes / 4; ++k) t[k] = s[k] + s[k + kLanes / 4];
  return (t[0] + t[2]) + (t[1] + t[3]);
}

// Huge pages are 2 MiB on x86-64; smaller arrays come from the ordinary heap.
constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

// ---------------------------------------------------------------------------------------------
// ExactSum

void ExactSum::Carry() {
  // Digits k < kDigits − 1 into [0, 2^32), the sign and the rest into the top one.
  for (std::size_t k = 0; k + 1 < kDigits; ++k) {
    const std::int64_t carry = digits_[k] >> 32;  // arithmetic shift: floor(d / 2^32)
    digits_[k] -= carry * (std::int64_t{1} << 32);
    digits_[k + 1] += carry;
  }
  pending_ = 0;
}

void ExactSum::Add(const ExactSum& other) {
  ExactSum carried = other;
  carried.Carry();
  Carry();
  for (std::size_t k = 0; k < kDigits; ++k) digits_[k] += carried.digits_[k];
  special_ += other.special_;
  pending_ = 2;  // each digit now holds less than 2^33 in magnitude
}

double ExactSum::total() const {
  ExactSum c = *this;
  c.Carry();
  std::size_t top = kDigits;
  while (top > 0 && c.digits_[top - 1] == 0) --top;
  if (top == 0) return special_;
  // The three leading digits (96 bits, the rest weighs < 2^−64 of them), in long double
  // (64-bit mantissa: the first two digits exactly), scaled by the weight of the third.
  const std::size_t lead = top - 1;
  long double value = static_cast<long double>(c.digits_[lead]);
  for (std::size_t k = 1; k <= 2; ++k) {
    value *= 4294967296.0L;
    if (lead >= k) value += static_cast<long double>(c.digits_[lead - k]);
  }
  const int exponent = 32 * static_cast<int>(lead) - 64 - 1074;
  return static_cast<double>(std::ldexp(value, exponent)) + special_;
}

// ---------------------------------------------------------------------------------------------
// LargeArray

template <typename T>
LargeArray<T>::LargeArray(std::size_t size, const ArrayStorage& storage) : size_(size) {
  const std::size_t bytes = size * sizeof(T);
  if (bytes < kHugePage) {
    data_ = new T[size == 0 ? 1 : size]();
    return;
  }
  if (storage.file_backed()) {
    // Page cache of a scratch file (zero-filled, space reserved, huge pages hinted).
    bytes_ = bytes;
    base_ = MapScratchFile(storage.scratch_dir, bytes);
    data_ = static_cast<T*>(base_);
    return;
  }
  // Map one huge page more than needed and start the array on a 2 MiB boundary, so that every
  // full huge page of the array can be backed by one.
  bytes_ = bytes + kHugePage;
  void* base = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (base == MAP_FAILED) throw std::bad_alloc();
  const auto address = reinterpret_cast<std::uintptr_t>(base);
  const std::uintptr_t aligned = (address + kHugePage - 1) & ~(std::uintptr_t{kHugePage} - 1);
  madvise(reinterpret_cast<void*>(aligned), bytes, MADV_HUGEPAGE);
  base_ = base;
  data_ = reinterpret_cast<T*>(aligned);
}

template <typename T>
LargeArray<T>::LargeArray(LargeArray&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      base_(std::exchange(other.base_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      bytes_(std::exchange(other.bytes_, 0)) {}

template <typename T>
LargeArray<T>& LargeArray<T>::operator=(LargeArray&& other) noexcept {
  if (this != &other) {
    Release();
    data_ = std::exchange(other.data_, nullptr);
    base_ = std::exchange(other.base_, nullptr);
    size_ = std::exchange(other.size_, 0);
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

template <typename T>
LargeArray<T>::~LargeArray() {
  Release();
}

template <typename T>
void LargeArray<T>::Release() {
  if (base_ != nullptr) {
    munmap(base_, bytes_);
  } else {
    delete[] data_;
  }
  data_ = nullptr;
  base_ = nullptr;
  size_ = 0;
  bytes_ = 0;
}

template class LargeArray<double>;
template class LargeArray<float>;

void AdviseHugePages(void* data, std::size_t bytes) {
  if (bytes < 2 * kHugePage) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(std::uintptr_t{kHugePage} - 1);
  const std::uintptr_t last = (begin + bytes) & ~(std::uintptr_t{kHugePage} - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// ---------------------------------------------------------------------------------------------
// Prefix sums

PrefixSums BuildPrefixSums(std::span<const double> x, const ArrayStorage& storage) {
  const std::size_t n = x.size();
  PrefixSums p{LargeArray<double>(n + 1, storage), LargeArray<float>(n + 1, storage)};
  double* hi = p.hi.data();
  float* lo = p.lo.data();
  // The line through the end points.
  const double x0 = n > 0 ? x[0] : 0.0;
  const double slope = n > 1 ? (x[n - 1] - x0) / static_cast<double>(n - 1) : 0.0;
  // Running sum s with its rounding errors collected in c (error-free TwoSum, no branches).
  double s = 0;
  double c = 0;
  float max_lo = 0;
  hi[0] = 0;
  lo[0] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = (x[k] - x0) - slope * static_cast<double>(k);
    const double t = s + v;
    const double b = t - s;
    c += (s - (t - b)) + (v - b);
    s = t;
    // Normalise s + c to hi + lo with |lo| ≤ ulp(hi)/2 (TwoSum again) and keep lo as float.
    const double h = s + c;
    const double hb = h - s;
    hi[k + 1] = h;
    const auto l = static_cast<float>((s - (h - hb)) + (c - hb));
    lo[k + 1] = l;
    max_lo = std::max(max_lo, l < 0 ? -l : l);
  }
  p.max_abs_lo = static_cast<double>(max_lo);
  return p;
}

// ---------------------------------------------------------------------------------------------
// Overlapping stencils, several τ of a doubling chain per pass

namespace {

// Eight doubles (one AVX-512 register, two AVX2 ones) and eight floats, GCC vector extensions:
// explicit vectors keep every stream of a chain in registers (the compiler does not manage
// that from scalar loops: 3× slower measured).
typedef double Vec8 __attribute__((vector_size(64)));
typedef float Vec16f __attribute__((vector_size(64)));
typedef double Vec16 __attribute__((vector_size(128)));

inline void Load(Vec8& v, const double* p) { std::memcpy(&v, p, sizeof v); }
inline void Load(Vec16f& v, const float* p) { std::memcpy(&v, p, sizeof v); }
// The two halves of 16 floats as doubles. Converted as one 16-double vector: GCC then emits two
// full-width conversions (vcvtps2pd ymm → zmm); converting each 8-float half alone it splits
// them into four 128-bit ones and inserts (measured).
inline void Widen(const Vec16f& f, Vec8& low, Vec8& high) {
  const Vec16 d = __builtin_convertvector(f, Vec16);
  std::memcpy(&low, &d, sizeof low);
  std::memcpy(&high, reinterpret_cast<const char*>(&d) + sizeof low, sizeof high);
}
inline double Sum(const Vec8& v) {
  return ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
}

// G τ of a chain m[j+1] = 2 m[j]: u_a = x[i+a] − x[i] (shared between neighbours), d_j =
// u_{2m_j} − 2u_{m_j}. G + 2 loads per 8 terms of G τ instead of 3G.
template <int G>
inline __attribute__((always_inline)) void SecondChain(const ChainStreams<double>& s,
                                                       std::size_t count, double* sums) {
  const double* x = s.base;
  const double* p[G + 1];
  for (int j = 0; j <= G; ++j) p[j] = s.at[j];
  Vec8 acc[G] = {};
  Vec8 acc2[G] = {};
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    Vec8 b, b2, prev, prev2;
    Load(b, x + i);
    Load(b2, x + i + 8);
    Load(prev, p[0] + i);
    Load(prev2, p[0] + i + 8);
    prev -= b;
    prev2 -= b2;
#pragma GCC unroll 8
    for (int j = 0; j < G; ++j) {
      Vec8 next, next2;
      Load(next, p[j + 1] + i);
      Load(next2, p[j + 1] + i + 8);
      next -= b;
      next2 -= b2;
      const Vec8 d = next - 2.0 * prev;
      const Vec8 d2 = next2 - 2.0 * prev2;
      acc[j] += d * d;
      acc2[j] += d2 * d2;
      prev = next;
      prev2 = next2;
    }
  }
  for (int j = 0; j < G; ++j) {
    double sum = Sum(acc[j]) + Sum(acc2[j]);
    for (std::size_t t = i; t < count; ++t) {
      const double d = (p[j + 1][t] - x[t]) - 2.0 * (p[j][t] - x[t]);
      sum += d * d;
    }
    sums[j] = sum;
  }
}

// d_j = (x[i+3m_j] − x[i]) − 3(x[i+2m_j] − x[i+m_j]): two differences of nearby values and one
// multiply-add per term; the chain shares x[i+m_j] and x[i+2m_j] = x[i+m_{j+1}]. One
// accumulator per job and 8 terms per iteration keep G = 8 within the 32 registers.
template <int G>
inline __attribute__((always_inline)) void ThirdChain(const ChainStreams<double>& s,
                                                      std::size_t count, double* sums) {
  const double* x = s.base;
  const double* p[G + 1];
  const double* q[G];
  for (int j = 0; j < G; ++j) {
    p[j] = s.at[j];
    q[j] = s.third[j];
  }
  p[G] = s.at[G];
  Vec8 acc[G] = {};
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    Vec8 b, prev;
    Load(b, x + i);
    Load(prev, p[0] + i);
#pragma GCC unroll 8
    for (int j = 0; j < G; ++j) {
      Vec8 next, far;
      Load(next, p[j + 1] + i);
      Load(far, q[j] + i);
      const Vec8 d = (far - b) - 3.0 * (next - prev);
      acc[j] += d * d;
      prev = next;
    }
  }
  for (int j = 0; j < G; ++j) {
    double sum = Sum(acc[j]);
    for (std::size_t t = i; t < count; ++t) {
      const double d = (q[j][t] - x[t]) - 3.0 * (p[j + 1][t] - p[j][t]);
      sum += d * d;
    }
    sums[j] = sum;
  }
}

// As ThirdChain on the prefix sums P = hi + lo: D_j = D_hi + D_lo with
// D_hi = (hi_3m − hi_0) − 3(hi_2m − hi_m) in double (differences of nearby values, so nearly
// exact) and the same combination of the low parts in float: |lo| ≤ ulp(hi)/2, so float's 24
// bits on D_lo add ~1e-7 ulp(P), nothing. 16 terms per iteration: two double vectors, one
// float vector.
template <int G>
inline __attribute__((always_inline)) void PrefixChain(const ChainStreams<double>& hi,
                                                       const ChainStreams<float>& lo,
                                                       std::size_t count, double* sums) {
  const double* h = hi.base;
  const float* l = lo.base;
  Vec8 acc[G] = {};
  Vec8 acc2[G] = {};
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    Vec8 b, b2, prev, prev2;
    Vec16f bl, prev_l;
    Load(b, h + i);
    Load(b2, h + i + 8);
    Load(bl, l + i);
    Load(prev, hi.at[0] + i);
    Load(prev2, hi.at[0] + i + 8);
    Load(prev_l, lo.at[0] + i);
#pragma GCC unroll 8
    for (int j = 0; j < G; ++j) {
      Vec8 next, next2, far, far2;
      Vec16f next_l, far_l;
      Load(next, hi.at[j + 1] + i);
      Load(next2, hi.at[j + 1] + i + 8);
      Load(next_l, lo.at[j + 1] + i);
      Load(far, hi.third[j] + i);
      Load(far2, hi.third[j] + i + 8);
      Load(far_l, lo.third[j] + i);
      const Vec16f d_l = (far_l - bl) - 3.0f * (next_l - prev_l);
      Vec8 d_l0, d_l1;
      Widen(d_l, d_l0, d_l1);
      const Vec8 d = ((far - b) - 3.0 * (next - prev)) + d_l0;
      const Vec8 d2 = ((far2 - b2) - 3.0 * (next2 - prev2)) + d_l1;
      acc[j] += d * d;
      acc2[j] += d2 * d2;
      prev = next;
      prev2 = next2;
      prev_l = next_l;
    }
  }
  auto window = [&](const double* hp, const float* lp, std::size_t t) {
    return (hp[t] - h[t]) + (static_cast<double>(lp[t]) - static_cast<double>(l[t]));
  };
  for (int j = 0; j < G; ++j) {
    double sum = Sum(acc[j]) + Sum(acc2[j]);
    for (std::size_t t = i; t < count; ++t) {
      const double d =
          window(hi.third[j], lo.third[j], t) -
          3.0 * (window(hi.at[j + 1], lo.at[j + 1], t) - window(hi.at[j], lo.at[j], t));
      sum += d * d;
    }
    sums[j] = sum;
  }
}

}  // namespace

GYROLAB_ALLAN_CLONES
void SumSquaresSecondDifferenceChain(const ChainStreams<double>& x, std::size_t jobs,
                                     std::size_t count, double* sums) {
  switch (jobs) {
    case 1:
      SecondChain<1>(x, count, sums);
      break;
    case 2:
      SecondChain<2>(x, count, sums);
      break;
    case 3:
      SecondChain<3>(x, count, sums);
      break;
    case 4:
      SecondChain<4>(x, count, sums);
      break;
    case 5:
      SecondChain<5>(x, count, sums);
      break;
    case 6:
      SecondChain<6>(x, count, sums);
      break;
    case 7:
      SecondChain<7>(x, count, sums);
      break;
    default:
      SecondChain<8>(x, count, sums);
      break;
  }
}

GYROLAB_ALLAN_CLONES
void SumSquaresThirdDifferenceChain(const ChainStreams<double>& x, std::size_t jobs,
                                    std::size_t count, double* sums) {
  switch (jobs) {
    case 1:
      ThirdChain<1>(x, count, sums);
      break;
    case 2:
      ThirdChain<2>(x, count, sums);
      break;
    case 3:
      ThirdChain<3>(x, count, sums);
      break;
    case 4:
      ThirdChain<4>(x, count, sums);
      break;
    case 5:
      ThirdChain<5>(x, count, sums);
      break;
    case 6:
      ThirdChain<6>(x, count, sums);
      break;
    case 7:
      ThirdChain<7>(x, count, sums);
      break;
    default:
      ThirdChain<8>(x, count, sums);
      break;
  }
}

GYROLAB_ALLAN_CLONES
void SumSquaresThirdDifferenceOfPrefixChain(const ChainStreams<double>& hi,
                                            const ChainStreams<float>& lo, std::size_t jobs,
                                            std::size_t count, double* sums) {
  switch (jobs) {
    case 1:
      PrefixChain<1>(hi, lo, count, sums);
      break;
    case 2:
      PrefixChain<2>(hi, lo, count, sums);
      break;
    case 3:
      PrefixChain<3>(hi, lo, count, sums);
      break;
    case 4:
      PrefixChain<4>(hi, lo, count, sums);
      break;
    case 5:
      PrefixChain<5>(hi, lo, count, sums);
      break;
    case 6:
      PrefixChain<6>(hi, lo, count, sums);
      break;
    case 7:
      PrefixChain<7>(hi, lo, count, sums);
      break;
    default:
      PrefixChain<8>(hi, lo, count, sums);
      break;
  }
}

// ---------------------------------------------------------------------------------------------
// Non-overlapping stencils (stride m): N/m terms, cheap except at m = 2, 4.

double SumSquaresSecondDifferenceStrided(const double* x, std::size_t m, std::size_t count) {
  double acc[4] = {};
  for (std::size_t k = 0; k < count; ++k) {
    const double* p = x + k * m;
    const double d = (p[2 * m] - p[m]) - (p[m] - p[0]);
    acc[k % 4] += d * d;
  }
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

double SumSquaresThirdDifferenceStrided(const double* x, std::size_t m, std::size_t count) {
  double acc[4] = {};
  for (std::size_t k = 0; k < count; ++k) {
    const double* p = x + k * m;
    const double d = (p[3 * m] - p[0]) - 3.0 * (p[2 * m] - p[m]);
    acc[k % 4] += d * d;
  }
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

// ---------------------------------------------------------------------------------------------
// TOTDEV ends

GYROLAB_ALLAN_CLONES
double SumSquaresTotdevEnds(const double* x, std::size_t n, std::size_t m) {
  CompensatedSum total;
  // Left end, a = 1..m−1: x*_{i−m} = 2x[0] − x[m−a] (1-based i = a + 1 ≤ m).
  const double first = x[0];
  for (std::size_t a0 = 1; a0 < m; a0 += 4096) {
    const std::size_t a_end = a0 + 4096 < m ? a0 + 4096 : m;
    double acc[kLanes] = {};
    std::size_t a = a0;
    for (; a + kLanes <= a_end; a += kLanes) {
      for (std::size_t k = 0; k < kLanes; ++k) {
        const double d = 2.0 * (first - x[a + k]) + (x[a + k + m] - x[m - a - k]);
        acc[k] += d * d;
      }
    }
    double tail = 0;
    for (; a < a_end; ++a) {
      const double d = 2.0 * (first - x[a]) + (x[a + m] - x[m - a]);
      tail += d * d;
    }
    total.Add(SumLanes(acc) + tail);
  }
  // Right end, b = n−m..n−2: x*_{i+m} = 2x[n−1] − x[2n−b−m−2] (1-based i = b + 1 > n − m).
  const double last = x[n - 1];
  const std::size_t mirror = 2 * n - m - 2;  // x*_{i+m} reads x[mirror − b]
  for (std::size_t b0 = n - m; b0 < n - 1; b0 += 4096) {
    const std::size_t b_end = b0 + 4096 < n - 1 ? b0 + 4096 : n - 1;
    double acc[kLanes] = {};
    std::size_t b = b0;
    for (; b + kLanes <= b_end; b += kLanes) {
      for (std::size_t k = 0; k < kLanes; ++k) {
        const double d = 2.0 * (last - x[b + k]) + (x[b + k - m] - x[mirror - b - k]);
        acc[k] += d * d;
      }
    }
    double tail = 0;
    for (; b < b_end; ++b) {
      const double d = 2.0 * (last - x[b]) + (x[b - m] - x[mirror - b]);
      tail += d * d;
    }
    total.Add(SumLanes(acc) + tail);
  }
  return total.total();
}

// ---------------------------------------------------------------------------------------------
// MTOTVAR / HTOTVAR subsequences

namespace {

// One 3m-point subsequence, given its cumulative sums c(a) = Σ_{j<a} v_j, a = 0..3m, as an
// inlined callable. Steps (SP 1065 eq 27 / eq 29):
//   0. subtract v_0 (a constant: the statistic ignores it; keeps the magnitudes local);
//   1. remove the half-average trend: means of the first and last floor(L/2) values, centres
//      ceil(L/2) apart, slope s per sample: p(a) = Σ_{j<a} (v_j − v_0 − s·j), L = 3m;
//   2. extend to 9m points [reversed, forward, reversed] (uninverted even reflection); its
//      cumulative sums q[0..3L] follow from p by index arithmetic:
//        q[L + a] = T + p(a),  q[k] = 2T − q[2L − k] (k ≤ L),  q[k] = 4T − q[4L − k] (k ≥ 2L),
//      with T = p(L);
//   3. Σ_{j<2L} w_j², w_j = (q[j+3m] − q[j]) − 3(q[j+2m] − q[j+m]) = m·(second difference of
//      the m-point averages of the extension).
// The extension is mirror-symmetric, and a third difference of a sequence that is odd about
// a point (up to a constant) is even about the mirrored point: w_j = w_{L−j} (0 ≤ j ≤ L) and
// w_j = w_{3L−j} (L ≤ j ≤ 2L). So only the L + 1 terms j = L − h..L + h, h = floor((L−1)/2)
// (plus j = L/2 and 3L/2 when L is even) are evaluated:
//   Σ_{j<2L} w_j² = 2 Σ_{j=L−h}^{L+h} w_j² + [L even] (w_{L/2}² + w_{3L/2}²),
// and q is only needed on [ceil(L/2), 3L − ceil(L/2)]: half the work of the direct sum.
template <typename Cumulative>
inline __attribute__((always_inline)) double ReflectedSubsequence(Cumulative c, std::size_t m,
                                                                  double* q) {
  const std::size_t length = 3 * m;  // L
  const double v0 = c(1);
  auto local = [&](std::size_t a) { return c(a) - static_cast<double>(a) * v0; };
  const std::size_t half = length / 2;
  const std::size_t apart = length - half;
  const double sum_first = local(half);
  const double sum_last = local(length) - local(apart);
  const double slope =
      (sum_last - sum_first) / (static_cast<double>(half) * static_cast<double>(apart));
  const double dl = static_cast<double>(length);
  const double total = local(length) - slope * (0.5 * dl * (dl - 1.0));

  // Step 2: the forward copy, then the needed halves of the mirrored ones.
  double* mid = q + length;
  for (std::size_t a = 0; a <= length; ++a) {
    const double da = static_cast<double>(a);
    mid[a] = total + ((c(a) - da * v0) - slope * (0.5 * da * (da - 1.0)));
  }
  const std::size_t from = (length + 1) / 2;  // ceil(L/2)
  const std::size_t to = 3 * length - from;
  for (std::size_t k = from; k < length; ++k) q[k] = 2.0 * total - q[2 * length - k];
  for (std::size_t k = 2 * length + 1; k <= to; ++k) q[k] = 4.0 * total - q[4 * length - k];

  // Step 3 on j = L − h .. L + h.
  const std::size_t h = (length - 1) / 2;
  const double* q0 = q + (length - h);
  const double* q1 = q0 + m;
  const double* q2 = q0 + 2 * m;
  const double* q3 = q0 + 3 * m;
  const std::size_t count = 2 * h + 1;
  Vec8 acc = {};
  Vec8 acc2 = {};
  std::size_t j = 0;
  for (; j + 16 <= count; j += 16) {
    Vec8 a0, a1, a2, a3, b0, b1, b2, b3;
    Load(a0, q0 + j);
    Load(a1, q1 + j);
    Load(a2, q2 + j);
    Load(a3, q3 + j);
    Load(b0, q0 + j + 8);
    Load(b1, q1 + j + 8);
    Load(b2, q2 + j + 8);
    Load(b3, q3 + j + 8);
    const Vec8 w = (a3 - a0) - 3.0 * (a2 - a1);
    const Vec8 w2 = (b3 - b0) - 3.0 * (b2 - b1);
    acc += w * w;
    acc2 += w2 * w2;
  }
  double sum = Sum(acc) + Sum(acc2);
  for (; j < count; ++j) {
    const double w = (q3[j] - q0[j]) - 3.0 * (q2[j] - q1[j]);
    sum += w * w;
  }
  sum *= 2.0;
  if (length % 2 == 0) {
    for (const std::size_t e : {length / 2, 3 * length / 2}) {
      const double w = (q[e + 3 * m] - q[e]) - 3.0 * (q[e + 2 * m] - q[e + m]);
      sum += w * w;
    }
  }
  return sum;
}

}  // namespace

GYROLAB_ALLAN_CLONES
double SumSquaresReflectedSubsequenceOfPrefix(const double* hi, const float* lo, std::size_t m,
                                              double* work) {
  const double h0 = hi[0];
  const double l0 = static_cast<double>(lo[0]);
  return ReflectedSubsequence(
      [=](std::size_t a) { return (hi[a] - h0) + (static_cast<double>(lo[a]) - l0); }, m, work);
}

GYROLAB_ALLAN_CLONES
double SumSquaresReflectedSubsequenceOfPhase(const double* x, std::size_t m, double* work) {
  const double x0 = x[0];
  return ReflectedSubsequence([=](std::size_t a) { return x[a] - x0; }, m, work);
}

// ---------------------------------------------------------------------------------------------
// Thêo1

GYROLAB_ALLAN_CLONES
double Theo1PartialSum(const double* x, std::size_t m, std::size_t count) {
  const std::size_t h = m / 2;
  const double* xm = x + m;
  CompensatedSum total;
  for (std::size_t delta = 0; delta < h; ++delta) {
    const double* left = x + (h - delta);   // x[i + h − δ]
    const double* right = x + (h + delta);  // x[i + h + δ]
    double acc[kLanes] = {};
    std::size_t i = 0;
    for (; i + kLanes <= count; i += kLanes) {
      for (std::size_t k = 0; k < kLanes; ++k) {
        const double d = (x[i + k] - left[i + k]) + (xm[i + k] - right[i + k]);
        acc[k] += d * d;
      }
    }
    double tail = 0;
    for (; i < count; ++i) {
      const double d = (x[i] - left[i]) + (xm[i] - right[i]);
      tail += d * d;
    }
    total.Add((SumLanes(acc) + tail) / static_cast<double>(h - delta));
  }
  return total.total();
}

}  // namespace gyrolab::reduction::allan::detail
