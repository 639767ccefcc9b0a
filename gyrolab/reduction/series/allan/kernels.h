#pragma once
// Internal to the Allan family (deviations.cc, bench): the inner loops and the buffers they use.
// Not a public API: names, signatures and layouts may change with the kernels.
//
// Every kernel returns plain sums of squares of a finite-difference stencil over phase x (or
// over its prefix sums P) in several independent vector accumulators (GCC vector extensions;
// AVX-512 / AVX2 / baseline clones chosen at run time, see kernels.cc). Stencils are written
// as differences of nearby values, (x[i+2m] − x[i+m]) − (x[i+m] − x[i]) or
// (x[i+3m] − x[i]) − 3(x[i+2m] − x[i+m]) rather than x[i+2m] − 2x[i+m] + x[i], so a large
// offset in x costs no digits. Callers pass at most a few thousand terms per call and add the
// partial sums exactly (ExactSum: the fused pass, whose result must not depend on the order in
// which its partial sums arrive) or with compensation (CompensatedSum), so the rounding error
// of a sum of n terms stays O(ε·√n) relative.
//
// Indices are 0-based: x[0..N−1], P[0..N].
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "gyrolab/core/memory.h"

namespace gyrolab::reduction::allan::detail {

// Threads of the fused Allan pass: 0 (default) uses every core the process may run on (its
// CPU affinity). The pass adds its partial sums exactly (ExactSum), so the results are
// identical for every thread count; this setting exists for tests that prove it and for
// benchmarks.
void SetFusedPassThreads(std::size_t threads);
std::size_t FusedPassThreads();

// Exact sum of doubles: each value is split into 32-bit digits of one fixed-point number that
// spans the whole double range (2^−1074 .. 2^1024 and carries), so the total is the same
// whatever the order of the adds, and total() rounds it once (to within an ulp). ~15 integer
// operations per Add. An infinity or NaN among the values makes the total inf or NaN.
class ExactSum {
 public:
  void Add(double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    const std::uint64_t biased = (bits >> 52) & 0x7ff;
    if (biased == 0x7ff) {
      special_ += value;
      return;
    }
    // value = mantissa · 2^(e − 1074), mantissa < 2^53.
    std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
    std::uint64_t e = 0;
    if (biased != 0) {
      mantissa |= std::uint64_t{1} << 52;
      e = biased - 1;
    }
    const std::size_t digit = e >> 5;
    const std::uint64_t shift = e & 31;
    const auto low = static_cast<std::int64_t>((mantissa << shift) & 0xffffffff);
    const auto high = static_cast<std::int64_t>(mantissa >> (32 - shift));
    if ((bits >> 63) != 0) {
      digits_[digit] -= low;
      digits_[digit + 1] -= high;
    } else {
      digits_[digit] += low;
      digits_[digit + 1] += high;
    }
    if (++pending_ == kCarryEvery) Carry();
  }
  void Add(const ExactSum& other);
  double total() const;

 private:
  // Digit k weighs 2^(32k − 1074); 65 digits hold any finite double, 3 more the carries of
  // 2^64 adds of the largest.
  static constexpr std::size_t kDigits = 68;
  // An Add puts < 2^53 into a digit: carry before 2^10 of them can overflow 2^63.
  static constexpr int kCarryEvery = 512;
  void Carry();

  std::int64_t digits_[kDigits] = {};
  int pending_ = 0;
  double special_ = 0;  // sum of the infinities and NaNs
};

// Neumaier (improved Kahan) running sum: total() carries the rounding error of every add.
class CompensatedSum {
 public:
  void Add(double value) {
    const double t = sum_ + value;
    if ((sum_ >= 0 ? sum_ : -sum_) >= (value >= 0 ? value : -value)) {
      compensation_ += (sum_ - t) + value;
    } else {
      compensation_ += (value - t) + sum_;
    }
    sum_ = t;
  }
  double total() const { return sum_ + compensation_; }

 private:
  double sum_ = 0;
  double compensation_ = 0;
};

// A large zero-initialised array of trivially copyable T. Allocation policy `storage`: anonymous
// memory with transparent huge pages requested (madvise(MADV_HUGEPAGE); first touch of 4 KiB
// pages costs ~0.2 GB/s on the project's machines, huge pages 0.5-10 GB/s), or, when
// storage.file_backed(), a shared mapping of an unlinked scratch file (core/memory.h: page cache
// rather than anonymous memory, for records larger than memory). Below 2 MiB always the heap.
// Move-only.
template <typename T>
class LargeArray {
 public:
  LargeArray() = default;
  explicit LargeArray(std::size_t size, const ArrayStorage& storage = {});
  LargeArray(LargeArray&& other) noexcept;
  LargeArray& operator=(LargeArray&& other) noexcept;
  LargeArray(const LargeArray&) = delete;
  LargeArray& operator=(const LargeArray&) = delete;
  ~LargeArray();

  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  void Release();
  T* data_ = nullptr;
  void* base_ = nullptr;  // start of the mapping when mmap'ed (anonymous or file), else nullptr
  std::size_t size_ = 0;
  std::size_t bytes_ = 0;  // length of the mapping
};

// Asks for transparent huge pages on the 2 MiB-aligned interior of [data, data + bytes) (memory
// not yet touched: a std::vector after reserve()); a no-op for less than a few MiB.
void AdviseHugePages(void* data, std::size_t bytes);

extern template class LargeArray<double>;
extern template class LargeArray<float>;

// Prefix sums P[k] = Σ_{i<k} x̃_i, k = 0..N, of the phase less the line through its end
// points, x̃_i = x_i − x_0 − b·i with b = (x_{N−1} − x_0)/(N − 1): MDEV, TDEV and MTOTDEV ignore
// a linear phase, and without it a record with a frequency offset (a gyro's bias) has
// |P| ~ N²·|b|. Summed with TwoSum compensation and stored as a double-float pair
// P[k] ≈ hi[k] + lo[k] (|lo| ≤ ulp(hi)/2): ~80 bits, so differences P[a] − P[b] keep the digits
// of a direct window sum even when |P| ~ N^1.5·|x| (a random walk, N = 1e9). 12 bytes per point.
struct PrefixSums {
  LargeArray<double> hi;
  LargeArray<float> lo;
  double max_abs_lo = 0;  // max |lo[k]|: bounds what hi alone misses
};

// Builds the prefix sums of x (one O(N) pass, sequential: ~1 ns per point) in `storage`.
PrefixSums BuildPrefixSums(std::span<const double> x, const ArrayStorage& storage = {});

// The fused stencils for 1 ≤ jobs ≤ kMaxChain averaging factors m[0..jobs−1] of a doubling
// chain, m[j+1] = 2·m[j] (one job is a chain too), over terms i < count; sums[j] receives job
// j's sum of squares. Neighbours share streams: G τ of the second difference cost G + 2 loads
// per 8 terms, not 3G (3× faster measured). Each job's sum is computed by the same operations
// whatever the other jobs of the call, so it does not depend on how τ are grouped.
inline constexpr std::size_t kMaxChain = 8;

// Where a chain reads, at its first term: base = x, at[j] = x + m[j] (j < jobs),
// at[jobs] = x + 2·m[jobs−1], third[j] = x + 3·m[j] (third differences only). The streams
// need not lie in one array: the column traversal of the fused pass points them into a ring
// of copied cells.
template <typename T>
struct ChainStreams {
  const T* base = nullptr;
  const T* at[kMaxChain + 1] = {};
  const T* third[kMaxChain] = {};
};

// The streams of the chain m[0..jobs−1] in one array starting at x.
template <typename T>
ChainStreams<T> StreamsOf(const T* x, const std::size_t* m, std::size_t jobs) {
  ChainStreams<T> s;
  s.base = x;
  for (std::size_t j = 0; j < jobs; ++j) {
    s.at[j] = x + m[j];
    s.third[j] = x + 3 * m[j];
  }
  s.at[jobs] = x + 2 * m[jobs - 1];
  return s;
}

// Σ_i ((x[i+2m] − x[i]) − 2(x[i+m] − x[i]))²: OADEV, the centre of TOTDEV, ADEV at m = 1.
void SumSquaresSecondDifferenceChain(const ChainStreams<double>& x, std::size_t jobs,
                                     std::size_t count, double* sums);

// Σ_i ((x[i+3m] − x[i]) − 3(x[i+2m] − x[i+m]))²: OHDEV, HDEV and HTOTDEV at m = 1.
void SumSquaresThirdDifferenceChain(const ChainStreams<double>& x, std::size_t jobs,
                                    std::size_t count, double* sums);

// Σ_j D_j² with D_j = P[j+3m] − 3P[j+2m] + 3P[j+m] − P[j] from P = hi + lo (the streams of hi
// and of lo): m times the second difference of m-point phase averages, MDEV and TDEV.
void SumSquaresThirdDifferenceOfPrefixChain(const ChainStreams<double>& hi,
                                            const ChainStreams<float>& lo, std::size_t jobs,
                                            std::size_t count, double* sums);

// Non-overlapping versions, stride m: Σ_{k<count} of the second (ADEV) or third (HDEV)
// difference of x[k·m], x[(k+1)·m], ...
double SumSquaresSecondDifferenceStrided(const double* x, std::size_t m, std::size_t count);
double SumSquaresThirdDifferenceStrided(const double* x, std::size_t m, std::size_t count);

// TOTDEV's reflected ends for 2 ≤ m ≤ (N − 1)/2, by index arithmetic on x[0..n−1]
// (x*_{1−j} = 2x_1 − x_{1+j}, x*_{N+j} = 2x_N − x_{N−j}, SP 1065 eq 25, 1-based):
//   left:  Σ_{a=1}^{m−1} (2(x[0] − x[a]) + (x[a+m] − x[m−a]))²
//   right: Σ_{b=n−m}^{n−2} (2(x[n−1] − x[b]) + (x[b−m] − x[2n−b−m−2]))²
double SumSquaresTotdevEnds(const double* x, std::size_t n, std::size_t m);

// One 3m-point subsequence of MTOTVAR / HTOTVAR (SP 1065 eq 27, 29), starting at n: the
// subsequence's values v minus v_0 (a constant, which the statistic ignores), minus the linear
// trend fitted by half averages, extended to 9m points by uninverted even reflection; returns
// Σ_{j<6m} w_j², w_j = m·(ā_j − 2ā_{j+m} + ā_{j+2m}) with ā the m-point averages of the
// extension. MTOTVAR: v = phase, from the prefix sums (hi, lo point at P[n]); HTOTVAR:
// v = frequency·τ0 = first differences of phase (x points at x[n]). `work` holds 9m + 1 doubles.
double SumSquaresReflectedSubsequenceOfPrefix(const double* hi, const float* lo, std::size_t m,
                                              double* work);
double SumSquaresReflectedSubsequenceOfPhase(const double* x, std::size_t m, double* work);

// Thêo1 partial sum for phase indices i in [0, count) (x points at x[i0]), m even, h = m/2:
//   Σ_{δ=0}^{h−1} 1/(h − δ) Σ_{i<count} ((x[i] − x[i+h−δ]) + (x[i+m] − x[i+h+δ]))²
double Theo1PartialSum(const double* x, std::size_t m, std::size_t count);

}  // namespace gyrolab::reduction::allan::detail
