#include "gyrolab/reduction/allan/deviations.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/reduction/allan/kernels.h"

namespace gyrolab::reduction::allan {

// Lazily built data shared by every Compute of one PhaseSeries.
struct PhaseSeries::Cache {
  ArrayStorage storage;  // where the prefix sums go
  std::once_flag prefix_once;
  detail::PrefixSums prefix;
};

namespace {

using detail::CompensatedSum;

// Terms per tile of the fused pass: 4096 doubles = 32 KiB per stream, so the few tens of
// streams of an octave grid stay in L2 while every τ consumes its tile.
constexpr std::size_t kTile = 4096;
// Fixed decomposition of the fused pass (see RunFusedPass): results never depend on threads.
constexpr std::size_t kFusedBlocks = 64;
// Below this many (tile, τ) pairs the pass runs on one thread.
constexpr std::size_t kParallelMinTileJobs = 4096;
std::atomic<std::size_t> fused_pass_threads{0};
// Phase points per tile of Thêo1 (every δ of a tile reuses the tile's data from L1/L2).
constexpr std::size_t kTheo1Tile = 1024;

// The stencils the fused pass evaluates.
enum class Stencil {
  kSecond,           // x[i+2m] − 2x[i+m] + x[i]: OADEV, TOTDEV centre, ADEV at m = 1
  kThird,            // x[i+3m] − 3x[i+2m] + 3x[i+m] − x[i]: OHDEV, HDEV and HTOTDEV at m = 1
  kThirdOfPrefix,    // same on the prefix sums P = hi + lo: MDEV, TDEV
  kThirdOfPrefixHi,  // same on hi alone, where lo cannot matter (PrefixHiSuffices)
};

// One (stencil, m) of the fused pass: its term count and running sum of squares.
struct FusedJob {
  Stencil stencil;
  std::size_t m;
  std::size_t count;
  CompensatedSum sum;
};

bool UsesPrefixSums(Statistic s) {
  return s == Statistic::kMdev || s == Statistic::kTdev || s == Statistic::kMtotdev ||
         s == Statistic::kTtotdev;
}

// The rule TermCount(s, N, m) ≥ 1 in words, for error messages.
std::string RuleOf(Statistic s) {
  switch (s) {
    case Statistic::kAdev:
      return "floor((N-1)/m) - 1 >= 1, i.e. m <= (N-1)/2";
    case Statistic::kOadev:
      return "N - 2m >= 1";
    case Statistic::kMdev:
    case Statistic::kTdev:
    case Statistic::kMtotdev:
    case Statistic::kTtotdev:
      return "N - 3m + 1 >= 1";
    case Statistic::kHdev:
      return "floor((N-1)/m) - 2 >= 1, i.e. m <= (N-1)/3";
    case Statistic::kOhdev:
    case Statistic::kHtotdev:
      return "N - 3m >= 1";
    case Statistic::kTotdev:
      return "1 <= m <= N - 1";
    case Statistic::kTheo1:
      return "m even and 2 <= m <= N - 1";
  }
  return "";
}

// Sum of squares of TOTDEV over i = 2..N−1 (1-based) by the reflection rule, any m ≤ N − 1:
// the general path for m > (N − 1)/2, where both ends of one term may be reflected.
double TotdevSumGeneral(std::span<const double> x, std::size_t m) {
  const auto n = static_cast<std::int64_t>(x.size());
  const auto mm = static_cast<std::int64_t>(m);
  // x*_k, 1-based k.
  auto star = [&](std::int64_t k) {
    if (k < 1) return 2.0 * x[0] - x[static_cast<std::size_t>(2 - k - 1)];
    if (k > n)
      return 2.0 * x[static_cast<std::size_t>(n - 1)] - x[static_cast<std::size_t>(2 * n - k - 1)];
    return x[static_cast<std::size_t>(k - 1)];
  };
  CompensatedSum total;
  for (std::int64_t i = 2; i <= n - 1; ++i) {
    const double d = (star(i + mm) - star(i)) - (star(i) - star(i - mm));
    total.Add(d * d);
  }
  return total.total();
}

// Evaluates `jobs` (m[j] of one stencil) over terms [t0, t0 + len) into sums[j].
void RunChain(Stencil stencil, std::span<const double> x, const detail::PrefixSums* prefix,
              std::size_t t0, const std::size_t* m, std::size_t jobs, std::size_t len,
              double* sums) {
  switch (stencil) {
    case Stencil::kSecond:
      detail::SumSquaresSecondDifferenceChain(x.data() + t0, m, jobs, len, sums);
      break;
    case Stencil::kThird:
      detail::SumSquaresThirdDifferenceChain(x.data() + t0, m, jobs, len, sums);
      break;
    case Stencil::kThirdOfPrefix:
      detail::SumSquaresThirdDifferenceOfPrefixChain(prefix->hi.data() + t0, prefix->lo.data() + t0,
                                                     m, jobs, len, sums);
      break;
    case Stencil::kThirdOfPrefixHi:
      detail::SumSquaresThirdDifferenceChain(prefix->hi.data() + t0, m, jobs, len, sums);
      break;
  }
}

// Largest relative error of MVAR(m) allowed from evaluating D_j on hi alone: 1e-11, i.e. ~11
// significant digits of σ stay exact (Stable32 prints 5).
constexpr double kPrefixHiTolerance = 1e-11;

// True when dropping the low parts cannot move MVAR at m by more than kPrefixHiTolerance:
// |D_lo| ≤ 8·max|lo| =: δ per term, so the relative error of Σ D² is ≤ 2δ/rms(D) + (δ/rms)².
// rms(D) is estimated from 1024 evenly spread terms with the full hi + lo formula (it only
// chooses the kernel; a 100× misestimate still leaves ~9 digits).
bool PrefixHiSuffices(const detail::PrefixSums& prefix, std::size_t m, std::size_t count) {
  const double delta = 8.0 * prefix.max_abs_lo;
  if (delta == 0) return true;
  const std::size_t samples = std::min<std::size_t>(count, 1024);
  double sum = 0;
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t j = k * (count / samples);
    auto at = [&](std::size_t i) {
      return std::make_pair(prefix.hi[i], static_cast<double>(prefix.lo[i]));
    };
    const auto [h0, l0] = at(j);
    const auto [h1, l1] = at(j + m);
    const auto [h2, l2] = at(j + 2 * m);
    const auto [h3, l3] = at(j + 3 * m);
    const double d = ((h3 - h0) - 3.0 * (h2 - h1)) + ((l3 - l0) - 3.0 * (l2 - l1));
    sum += d * d;
  }
  const double rms = std::sqrt(sum / static_cast<double>(samples));
  return 2.0 * delta <= kPrefixHiTolerance * rms;
}

// Runs every job over its term range, tile by tile: each tile of every τ is consumed while
// the streams it shares with the other τ are in cache. Jobs of one stencil whose m double
// (an octave grid) run as chains that load each shared stream once. `jobs` is sorted by
// (stencil, m).
void RunFusedPass(std::span<const double> x, const detail::PrefixSums* prefix,
                  std::vector<FusedJob>& jobs) {
  // Chains: runs of consecutive jobs with the same stencil and m[j+1] = 2·m[j].
  struct Chain {
    std::size_t first;
    std::size_t size;
    std::size_t shortest;  // smallest term count in the chain (its last job's)
    std::size_t m[detail::kMaxChain];
  };
  // Longest chain per stencil, measured (L1-resident, AVX-512): beyond these the kernels run
  // out of vector registers. Second difference 8 (~20 G terms/s), third 6 (~11 G), third of
  // hi + lo 4 (~4.7 G; it gains little from sharing).
  auto longest_chain = [](Stencil stencil) -> std::size_t {
    switch (stencil) {
      case Stencil::kSecond:
        return detail::kMaxChain;
      case Stencil::kThird:
      case Stencil::kThirdOfPrefixHi:
        return 6;
      case Stencil::kThirdOfPrefix:
        return 4;
    }
    return 1;
  };
  std::vector<Chain> chains;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const bool extends = !chains.empty() && chains.back().size < longest_chain(jobs[k].stencil) &&
                         jobs[k - 1].stencil == jobs[k].stencil && jobs[k].m == 2 * jobs[k - 1].m;
    if (!extends) chains.push_back(Chain{k, 0, jobs[k].count, {}});
    Chain& chain = chains.back();
    chain.m[chain.size++] = jobs[k].m;
    chain.shortest = std::min(chain.shortest, jobs[k].count);
  }
  std::size_t longest = 0;
  for (const FusedJob& job : jobs) longest = std::max(longest, job.count);
  const std::size_t tiles = (longest + kTile - 1) / kTile;

  // The tiles are split into a FIXED number of contiguous blocks whatever the thread count;
  // each block sums its tiles per job, and the block sums are added in block order. So the
  // result is the same on 1 or 2 (or 64) threads; threads only decide who computes a block.
  const std::size_t blocks = std::min<std::size_t>(kFusedBlocks, std::max<std::size_t>(tiles, 1));
  std::vector<detail::CompensatedSum> block_sums(blocks * jobs.size());
  auto run_block = [&](std::size_t b) {
    const std::size_t first_tile = b * tiles / blocks, end_tile = (b + 1) * tiles / blocks;
    detail::CompensatedSum* sum_of = &block_sums[b * jobs.size()];
    double sums[detail::kMaxChain];
    for (std::size_t tile = first_tile; tile < end_tile; ++tile) {
      const std::size_t t0 = tile * kTile;
      for (const Chain& chain : chains) {
        const Stencil stencil = jobs[chain.first].stencil;
        if (t0 + kTile <= chain.shortest) {
          // The whole tile for every τ of the chain.
          RunChain(stencil, x, prefix, t0, chain.m, chain.size, kTile, sums);
          for (std::size_t j = 0; j < chain.size; ++j) sum_of[chain.first + j].Add(sums[j]);
          continue;
        }
        // The end of the data: each τ up to its own last term.
        for (std::size_t j = 0; j < chain.size; ++j) {
          const FusedJob& job = jobs[chain.first + j];
          if (t0 >= job.count) continue;
          RunChain(stencil, x, prefix, t0, &chain.m[j], 1, std::min(kTile, job.count - t0), sums);
          sum_of[chain.first + j].Add(sums[0]);
        }
      }
    }
  };
  // Threads only pay off on long records (thread start ~50 µs).
  std::size_t threads = detail::FusedPassThreads();
  if (tiles * jobs.size() < kParallelMinTileJobs) threads = 1;
  threads = std::min(threads, blocks);
  if (threads <= 1) {
    for (std::size_t b = 0; b < blocks; ++b) run_block(b);
  } else {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t b = next++; b < blocks; b = next++) run_block(b);
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  for (std::size_t b = 0; b < blocks; ++b) {
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      jobs[k].sum.Add(block_sums[b * jobs.size() + k].total());
    }
  }
}

// A strided (non-overlapping) sum in chunks, so that no partial sum spans more than 2^16 terms.
template <typename Kernel>
double StridedSum(Kernel kernel, std::span<const double> x, std::size_t m, std::size_t count) {
  CompensatedSum total;
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  for (std::size_t k0 = 0; k0 < count; k0 += kChunk)
    total.Add(kernel(x.data() + k0 * m, m, std::min(kChunk, count - k0)));
  return total.total();
}

// Σ over the N − 3m + 1 (MTOTVAR, from prefix sums) or N − 3m (HTOTVAR, from phase)
// subsequences of the reflected second-difference sums.
double TotalSubsequenceSum(std::span<const double> x, const detail::PrefixSums* prefix,
                           std::size_t m, std::size_t subsequences, std::vector<double>& scratch) {
  scratch.resize(9 * m + 1);
  CompensatedSum total;
  for (std::size_t n = 0; n < subsequences; ++n) {
    total.Add(prefix != nullptr
                  ? detail::SumSquaresReflectedSubsequenceOfPrefix(
                        prefix->hi.data() + n, prefix->lo.data() + n, m, scratch.data())
                  : detail::SumSquaresReflectedSubsequenceOfPhase(x.data() + n, m, scratch.data()));
  }
  return total.total();
}

double Theo1Sum(std::span<const double> x, std::size_t m) {
  const std::size_t rows = x.size() - m;
  CompensatedSum total;
  for (std::size_t i0 = 0; i0 < rows; i0 += kTheo1Tile)
    total.Add(detail::Theo1PartialSum(x.data() + i0, m, std::min(kTheo1Tile, rows - i0)));
  return total.total();
}

// Index of the first non-finite value, or size() when all are finite.
std::size_t FirstNonFinite(std::span<const double> v) {
  // Fast check: any inf or NaN makes the sum of v·0 a NaN; the loop vectorises.
  double probe[8] = {};
  std::size_t i = 0;
  for (; i + 8 <= v.size(); i += 8)
    for (std::size_t k = 0; k < 8; ++k) probe[k] += v[i + k] * 0.0;
  double all = 0;
  for (double p : probe) all += p;
  for (; i < v.size(); ++i) all += v[i] * 0.0;
  if (!std::isnan(all)) return v.size();
  for (std::size_t j = 0; j < v.size(); ++j)
    if (!std::isfinite(v[j])) return j;
  return v.size();
}

void ValidateTau0(double tau0_s, const char* who) {
  if (!(tau0_s > 0) || !std::isfinite(tau0_s))
    throw ParameterError(fmt::format("{}: tau0 = {} s: must be finite and > 0", who, tau0_s));
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::int64_t TermCount(Statistic statistic, std::size_t n_phase, int m) {
  if (m < 1) return 0;
  const auto n = static_cast<std::int64_t>(n_phase);
  const std::int64_t mm = m;
  std::int64_t terms = 0;
  switch (statistic) {
    case Statistic::kAdev:
      terms = n >= 1 ? (n - 1) / mm - 1 : 0;
      break;
    case Statistic::kOadev:
      terms = n - 2 * mm;
      break;
    case Statistic::kMdev:
    case Statistic::kTdev:
    case Statistic::kMtotdev:
    case Statistic::kTtotdev:
      terms = n - 3 * mm + 1;
      break;
    case Statistic::kHdev:
      terms = n >= 1 ? (n - 1) / mm - 2 : 0;
      break;
    case Statistic::kOhdev:
    case Statistic::kHtotdev:
      terms = n - 3 * mm;
      break;
    case Statistic::kTotdev:
      terms = mm <= n - 1 ? n - 2 : 0;
      break;
    case Statistic::kTheo1:
      terms = (mm % 2 == 0 && mm <= n - 1) ? (n - mm) * (mm / 2) : 0;
      break;
  }
  return std::max<std::int64_t>(terms, 0);
}

std::vector<double> PhaseFromFrequency(std::span<const double> y, double tau0_s) {
  ValidateTau0(tau0_s, "PhaseFromFrequency");
  if (const std::size_t bad = FirstNonFinite(y); bad < y.size())
    throw ParameterError(
        fmt::format("PhaseFromFrequency: y[{}] = {}: must be finite", bad, y[bad]));
  // Reserve without touching, ask for huge pages, then write each point once (first touch of
  // 4 KiB pages costs ~0.2 GB/s on the project's machines).
  std::vector<double> x;
  x.reserve(y.size() + 1);
  detail::AdviseHugePages(x.data(), (y.size() + 1) * sizeof(double));
  // Compensated running sum (TwoSum); x[k] is the rounded compensated value.
  double s = 0;
  double c = 0;
  x.push_back(0.0);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double v = y[k] * tau0_s;
    const double t = s + v;
    const double b = t - s;
    c += (s - (t - b)) + (v - b);
    s = t;
    x.push_back(s + c);
  }
  return x;
}

// ---------------------------------------------------------------------------------------------
// PhaseSeries

PhaseSeries::PhaseSeries(std::span<const double> x, double tau0_s, ArrayStorage storage)
    : x_(x), tau0_s_(tau0_s), cache_(std::make_unique<Cache>()) {
  cache_->storage = std::move(storage);
  ValidateTau0(tau0_s, "PhaseSeries");
  if (x.size() < 2)
    throw ParameterError(
        fmt::format("PhaseSeries: N = {} phase points: need at least 2", x.size()));
  if (const std::size_t bad = FirstNonFinite(x); bad < x.size())
    throw ParameterError(fmt::format("PhaseSeries: x[{}] = {}: must be finite", bad, x[bad]));
}

PhaseSeries::~PhaseSeries() = default;
PhaseSeries::PhaseSeries(PhaseSeries&&) noexcept = default;
PhaseSeries& PhaseSeries::operator=(PhaseSeries&&) noexcept = default;

std::vector<AllanPoint> PhaseSeries::Compute(Statistic statistic, std::span<const int> m) const {
  const AllanRequest request{statistic, std::vector<int>(m.begin(), m.end())};
  return std::move(Compute(std::span<const AllanRequest>(&request, 1)).front());
}

std::vector<std::vector<AllanPoint>> PhaseSeries::Compute(
    std::span<const AllanRequest> requests) const {
  const std::size_t n = x_.size();
  const double tau0 = tau0_s_;

  // Every m must be defined for its statistic; fail before computing anything.
  bool needs_prefix = false;
  std::size_t widest_total = 0;  // largest m of MTOTDEV/TTOTDEV/HTOTDEV (scratch size)
  for (const AllanRequest& request : requests) {
    for (int m : request.m) {
      if (TermCount(request.statistic, n, m) < 1)
        throw ParameterError(fmt::format(
            "{}: m = {} is not defined for N = {} phase points (rule: {}); drop it with "
            "SelectAveragingFactors (tau_grid.h)",
            StatisticKey(request.statistic), m, n, RuleOf(request.statistic)));
      if (request.statistic == Statistic::kMtotdev || request.statistic == Statistic::kTtotdev ||
          request.statistic == Statistic::kHtotdev)
        widest_total = std::max(widest_total, static_cast<std::size_t>(m));
    }
    if (UsesPrefixSums(request.statistic) && !request.m.empty()) needs_prefix = true;
  }
  if (needs_prefix)
    std::call_once(cache_->prefix_once,
                   [&] { cache_->prefix = detail::BuildPrefixSums(x_, cache_->storage); });
  const detail::PrefixSums* prefix = needs_prefix ? &cache_->prefix : nullptr;

  // MDEV/TDEV's stencil at m: on hi + lo, or on hi alone where that is as exact.
  std::map<std::size_t, Stencil> mdev_stencils;
  auto mdev_stencil = [&](std::size_t m) {
    auto it = mdev_stencils.find(m);
    if (it == mdev_stencils.end())
      it = mdev_stencils
               .emplace(m, PrefixHiSuffices(*prefix, m, n - 3 * m + 1) ? Stencil::kThirdOfPrefixHi
                                                                       : Stencil::kThirdOfPrefix)
               .first;
    return it->second;
  };

  // Fused jobs, one per distinct (stencil, m), shared between statistics.
  std::map<std::pair<Stencil, std::size_t>, std::size_t> job_index;
  std::vector<FusedJob> jobs;
  auto fused = [&](Stencil stencil, std::size_t m, std::size_t count) {
    const auto key = std::make_pair(stencil, m);
    if (!job_index.contains(key)) {
      job_index.emplace(key, jobs.size());
      jobs.push_back(FusedJob{stencil, m, count, {}});
    }
  };
  for (const AllanRequest& request : requests) {
    for (int mi : request.m) {
      const auto m = static_cast<std::size_t>(mi);
      switch (request.statistic) {
        case Statistic::kAdev:
          if (m == 1) fused(Stencil::kSecond, 1, n - 2);
          break;
        case Statistic::kOadev:
          fused(Stencil::kSecond, m, n - 2 * m);
          break;
        case Statistic::kTotdev:
          if (2 * m <= n - 1) fused(Stencil::kSecond, m, n - 2 * m);
          break;
        case Statistic::kMdev:
        case Statistic::kTdev:
          fused(mdev_stencil(m), m, n - 3 * m + 1);
          break;
        case Statistic::kHdev:
        case Statistic::kHtotdev:
          if (m == 1) fused(Stencil::kThird, 1, n - 3);
          break;
        case Statistic::kOhdev:
          fused(Stencil::kThird, m, n - 3 * m);
          break;
        case Statistic::kMtotdev:
        case Statistic::kTtotdev:
        case Statistic::kTheo1:
          break;
      }
    }
  }
  // By stencil, then ascending m: neighbouring jobs share streams and form chains.
  std::sort(jobs.begin(), jobs.end(), [](const FusedJob& a, const FusedJob& b) {
    return a.stencil != b.stencil ? a.stencil < b.stencil : a.m < b.m;
  });
  for (std::size_t k = 0; k < jobs.size(); ++k)
    job_index[std::make_pair(jobs[k].stencil, jobs[k].m)] = k;
  RunFusedPass(x_, prefix, jobs);
  auto fused_sum = [&](Stencil stencil, std::size_t m) {
    return jobs[job_index.at(std::make_pair(stencil, m))].sum.total();
  };

  // The O(N·m) statistics, each m once (MTOTDEV and TTOTDEV share).
  std::vector<double> scratch;
  scratch.reserve(widest_total > 0 ? 9 * widest_total + 1 : 0);
  std::map<std::size_t, double> mtot_sums;

  std::vector<std::vector<AllanPoint>> results;
  results.reserve(requests.size());
  for (const AllanRequest& request : requests) {
    std::vector<AllanPoint>& points = results.emplace_back();
    points.reserve(request.m.size());
    for (int mi : request.m) {
      const auto m = static_cast<std::size_t>(mi);
      const double dm = static_cast<double>(m);
      const double tau = dm * tau0;
      const std::int64_t terms = TermCount(request.statistic, n, mi);
      const auto dterms = static_cast<double>(terms);
      double variance = 0;
      double tau_s = tau;
      switch (request.statistic) {
        case Statistic::kAdev: {
          // SP 1065 eq 7: second differences of x every m points.
          const double s = m == 1 ? fused_sum(Stencil::kSecond, 1)
                                  : StridedSum(detail::SumSquaresSecondDifferenceStrided, x_, m,
                                               static_cast<std::size_t>(terms));
          variance = s / (2.0 * dterms * tau * tau);
          break;
        }
        case Statistic::kOadev:
          // SP 1065 eq 11.
          variance = fused_sum(Stencil::kSecond, m) / (2.0 * dterms * tau * tau);
          break;
        case Statistic::kMdev:
        case Statistic::kTdev: {
          // SP 1065 eq 14 (D_j = m × second difference of m-point averages); TDEV eq 15.
          variance = fused_sum(mdev_stencil(m), m) / (2.0 * dm * dm * tau * tau * dterms);
          if (request.statistic == Statistic::kTdev) variance *= tau * tau / 3.0;
          break;
        }
        case Statistic::kHdev: {
          // SP 1065 eq 18: third differences of x every m points.
          const double s = m == 1 ? fused_sum(Stencil::kThird, 1)
                                  : StridedSum(detail::SumSquaresThirdDifferenceStrided, x_, m,
                                               static_cast<std::size_t>(terms));
          variance = s / (6.0 * dterms * tau * tau);
          break;
        }
        case Statistic::kOhdev:
          // SP 1065 eq 20.
          variance = fused_sum(Stencil::kThird, m) / (6.0 * dterms * tau * tau);
          break;
        case Statistic::kTotdev: {
          // SP 1065 eq 25: OADEV's sum over the centre plus the reflected ends.
          double s = 0;
          if (2 * m <= n - 1) {
            s = fused_sum(Stencil::kSecond, m);
            if (m >= 2) s += detail::SumSquaresTotdevEnds(x_.data(), n, m);
          } else {
            s = TotdevSumGeneral(x_, m);
          }
          variance = s / (2.0 * tau * tau * dterms);
          break;
        }
        case Statistic::kMtotdev:
        case Statistic::kTtotdev: {
          // SP 1065 eq 27; TTOTDEV eq 28 (τ²/3 · MTOTVAR).
          auto it = mtot_sums.find(m);
          if (it == mtot_sums.end())
            it = mtot_sums.emplace(m, TotalSubsequenceSum(x_, prefix, m, n - 3 * m + 1, scratch))
                     .first;
          variance = it->second / (12.0 * dm * dm * dm * tau * tau * dterms);
          if (request.statistic == Statistic::kTtotdev) variance *= tau * tau / 3.0;
          break;
        }
        case Statistic::kHtotdev: {
          // SP 1065 eq 29 on y = Δx/τ0; OHDEV at m = 1 as Stable32.
          if (m == 1) {
            variance = fused_sum(Stencil::kThird, 1) / (6.0 * dterms * tau * tau);
          } else {
            const double s = TotalSubsequenceSum(x_, nullptr, m, n - 3 * m, scratch);
            variance = s / (36.0 * dm * tau * tau * dterms);
          }
          break;
        }
        case Statistic::kTheo1: {
          // SP 1065 eq 30; τ = 0.75 m τ0.
          const auto rows = static_cast<double>(n - m);
          variance = Theo1Sum(x_, m) / (0.75 * rows * tau * tau);
          tau_s = 0.75 * tau;
          break;
        }
      }
      points.push_back(AllanPoint{mi, tau_s, std::sqrt(variance), terms});
    }
  }
  return results;
}

// ---------------------------------------------------------------------------------------------
// Free functions

std::vector<AllanPoint> Compute(Statistic statistic, std::span<const double> x, double tau0_s,
                                std::span<const int> m) {
  return PhaseSeries(x, tau0_s).Compute(statistic, m);
}

std::vector<AllanPoint> Adev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kAdev, x, tau0_s, m);
}
std::vector<AllanPoint> Oadev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kOadev, x, tau0_s, m);
}
std::vector<AllanPoint> Mdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kMdev, x, tau0_s, m);
}
std::vector<AllanPoint> Tdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kTdev, x, tau0_s, m);
}
std::vector<AllanPoint> Hdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kHdev, x, tau0_s, m);
}
std::vector<AllanPoint> Ohdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kOhdev, x, tau0_s, m);
}
std::vector<AllanPoint> Totdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kTotdev, x, tau0_s, m);
}
std::vector<AllanPoint> Mtotdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kMtotdev, x, tau0_s, m);
}
std::vector<AllanPoint> Ttotdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kTtotdev, x, tau0_s, m);
}
std::vector<AllanPoint> Htotdev(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kHtotdev, x, tau0_s, m);
}
std::vector<AllanPoint> Theo1(std::span<const double> x, double tau0_s, std::span<const int> m) {
  return Compute(Statistic::kTheo1, x, tau0_s, m);
}

namespace detail {

void SetFusedPassThreads(std::size_t threads) { fused_pass_threads = threads; }

std::size_t FusedPassThreads() {
  const std::size_t set = fused_pass_threads;
  return set > 0 ? set : std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace detail

}  // namespace gyrolab::reduction::allan
