#include "gyrolab/reduction/series/allan/deviations.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#if defined(__linux__)
#include <sched.h>
#endif

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/reduction/series/allan/kernels.h"

namespace gyrolab::reduction::allan {

// Lazily built data shared by every Compute of one PhaseSeries.
struct PhaseSeries::Cache {
  ArrayStorage storage;  // where the prefix sums go
  std::once_flag prefix_once;
  detail::PrefixSums prefix;
};

namespace {

using detail::CompensatedSum;

// Terms per tile of the fused pass's tiled traversal: 4096 doubles = 32 KiB per stream, so the
// streams of the τ below the column thresholds stay in L1/L2 while every τ consumes its tile.
constexpr std::size_t kTile = 4096;
// τ with m ≥ these (and m a multiple of kColumnCell) are traversed by columns (see RunColumns):
// their streams lie too far apart for one tile to share a cache, and would each read x from
// memory again. The prefix sums with their low parts (12 bytes per point, a heavier kernel)
// gain only from m = 2^17 on (measured).
constexpr std::size_t kByColumnsMinM = std::size_t{1} << 14;
constexpr std::size_t kPrefixByColumnsMinM = std::size_t{1} << 17;
// Terms per cell of the column traversal: every job traversed by columns is summed over the
// kColumnCell-aligned term ranges, whatever its chain.
constexpr std::size_t kColumnCell = 256;
// Bytes of a chain's ring (see RunColumns): it must stay in L2 (1 MiB per core on the project's
// machines) beside the streams in flight. Its columns are copied as wide as this allows, up to
// kTile terms: wide copies stream from memory ~4× faster than 2 KiB pieces. (Eight octaves
// need 257 or 385 columns and get the narrowest, kColumnCell.)
constexpr std::size_t kRingBytes = std::size_t{512} << 10;
// Columns are prefetched this many columns before they are copied.
constexpr std::size_t kColumnPrefetch = 4;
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

// One (stencil, m) of the fused pass: its term count and (once run) its sum of squares.
struct FusedJob {
  Stencil stencil;
  std::size_t m;
  std::size_t count;
  double sum = 0;
};

// Whether the job is traversed by columns. A property of the job alone, so that every job is
// summed over the same cells whatever the other jobs of the call.
bool ByColumns(const FusedJob& job) {
  const std::size_t min_m =
      job.stencil == Stencil::kThirdOfPrefix ? kPrefixByColumnsMinM : kByColumnsMinM;
  return job.m >= min_m && job.m % kColumnCell == 0;
}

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

// The arrays a stencil reads: x, or the prefix sums' hi (and lo).
struct Sources {
  const double* values;  // x or hi
  const float* low;      // lo (kThirdOfPrefix only), else nullptr
  std::size_t size;      // elements of values (and low)
};

Sources SourcesOf(Stencil stencil, std::span<const double> x, const detail::PrefixSums* prefix) {
  switch (stencil) {
    case Stencil::kSecond:
    case Stencil::kThird:
      return {x.data(), nullptr, x.size()};
    case Stencil::kThirdOfPrefix:
      return {prefix->hi.data(), prefix->lo.data(), prefix->hi.size()};
    case Stencil::kThirdOfPrefixHi:
      return {prefix->hi.data(), nullptr, prefix->hi.size()};
  }
  return {nullptr, nullptr, 0};
}

// Evaluates `jobs` chained jobs of one stencil over `count` terms from the given streams into
// sums[j].
void RunChain(Stencil stencil, const detail::ChainStreams<double>& values,
              const detail::ChainStreams<float>& low, std::size_t jobs, std::size_t count,
              double* sums) {
  switch (stencil) {
    case Stencil::kSecond:
      detail::SumSquaresSecondDifferenceChain(values, jobs, count, sums);
      break;
    case Stencil::kThird:
    case Stencil::kThirdOfPrefixHi:
      detail::SumSquaresThirdDifferenceChain(values, jobs, count, sums);
      break;
    case Stencil::kThirdOfPrefix:
      detail::SumSquaresThirdDifferenceOfPrefixChain(values, low, jobs, count, sums);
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

// A run of jobs of one stencil and one traversal whose m double: evaluated together, so that
// the streams they share are loaded once.
struct Chain {
  Stencil stencil;
  bool by_columns;
  std::size_t first;  // index of its first job
  std::size_t size;
  std::size_t m[detail::kMaxChain];
  std::size_t count[detail::kMaxChain];  // falling: m rises
};

// The jobs of a chain with a whole cell [c, c + width) left: a prefix of the chain.
std::size_t WholeJobs(const Chain& chain, std::size_t c, std::size_t width) {
  std::size_t whole = 0;
  while (whole < chain.size && c + width <= chain.count[whole]) ++whole;
  return whole;
}

// What one thread of the fused pass owns: its sums (exact, so threads can merge them in any
// order) and the rings of the column traversal.
struct FusedWorker {
  std::vector<detail::ExactSum> sums;  // per job
  std::vector<double> ring;
  std::vector<float> ring_low;
};

// Tiled traversal of the chains with m < kByColumnsMinM, tiles [first_tile, end_tile): each
// tile of every τ is consumed while the streams it shares with the other τ are in cache.
void RunTiles(std::span<const Chain> chains, std::span<const double> x,
              const detail::PrefixSums* prefix, std::size_t first_tile, std::size_t end_tile,
              FusedWorker& worker) {
  double sums[detail::kMaxChain];
  // The farthest stream of the tiled chains, per array: its next tile comes from memory, and
  // is prefetched one tile ahead (the hardware prefetcher alone leaves the kernels waiting:
  // 10-15% measured).
  std::size_t lead_x = 0;
  std::size_t lead_prefix = 0;
  bool with_low = false;
  for (const Chain& chain : chains) {
    if (chain.by_columns) continue;
    const std::size_t lead = (chain.stencil == Stencil::kSecond ? 2 : 3) * chain.m[chain.size - 1];
    if (chain.stencil == Stencil::kSecond || chain.stencil == Stencil::kThird) {
      lead_x = std::max(lead_x, lead);
    } else {
      lead_prefix = std::max(lead_prefix, lead);
      with_low = with_low || chain.stencil == Stencil::kThirdOfPrefix;
    }
  }
  auto prefetch = [](const auto* data, std::size_t size, std::size_t from, std::size_t step) {
    for (std::size_t e = from; e < std::min(size, from + kTile); e += step)
      __builtin_prefetch(data + e);
  };
  for (std::size_t tile = first_tile; tile < end_tile; ++tile) {
    const std::size_t t0 = tile * kTile;
    if (lead_x > 0) prefetch(x.data(), x.size(), t0 + kTile + lead_x, 8);
    if (lead_prefix > 0) {
      prefetch(prefix->hi.data(), prefix->hi.size(), t0 + kTile + lead_prefix, 8);
      if (with_low) prefetch(prefix->lo.data(), prefix->lo.size(), t0 + kTile + lead_prefix, 16);
    }
    for (const Chain& chain : chains) {
      if (chain.by_columns || t0 >= chain.count[0]) continue;
      const Sources src = SourcesOf(chain.stencil, x, prefix);
      auto run = [&](std::size_t j0, std::size_t n_jobs, std::size_t count) {
        const detail::ChainStreams<float> low =
            src.low != nullptr ? detail::StreamsOf(src.low + t0, &chain.m[j0], n_jobs)
                               : detail::ChainStreams<float>{};
        RunChain(chain.stencil, detail::StreamsOf(src.values + t0, &chain.m[j0], n_jobs), low,
                 n_jobs, count, sums);
        for (std::size_t j = 0; j < n_jobs; ++j) worker.sums[chain.first + j0 + j].Add(sums[j]);
      };
      // The jobs with the whole tile left together, then each other τ up to its last term.
      const std::size_t whole = WholeJobs(chain, t0, kTile);
      if (whole > 0) run(0, whole, kTile);
      for (std::size_t j = whole; j < chain.size && t0 < chain.count[j]; ++j)
        run(j, 1, chain.count[j] - t0);
    }
  }
}

// The columns (in units of M = m[0]) a chain reads beyond its term: 2^G (second difference,
// x[i + 2m]) or 3·2^(G−1) (third differences, x[i + 3m]) for its longest m = 2^(G−1)·M.
std::size_t ColumnSpan(const Chain& chain) {
  const std::size_t top = std::size_t{1} << (chain.size - 1);
  return chain.stencil == Stencil::kSecond ? 2 * top : 3 * top;
}

// Terms per copied column of a chain: a power of two in [kColumnCell, kTile] dividing M whose
// ring of ColumnSpan + 1 columns fits kRingBytes.
std::size_t ColumnWidth(const Chain& chain) {
  const std::size_t slots = ColumnSpan(chain) + 1;
  const std::size_t bytes = chain.stencil == Stencil::kThirdOfPrefix ? 12 : 8;
  std::size_t width = kTile;
  while (width > kColumnCell && (slots * width * bytes > kRingBytes || chain.m[0] % width != 0))
    width /= 2;
  return width;
}

// Column traversal of one chain with m[0] = M ≥ kByColumnsMinM, strips [first_strip,
// end_strip) of W = ColumnWidth terms. Every m of the chain is a multiple of M, so the terms
// i = s·W + k·M + r (strip s, column k, r < W) read x only at cells of the same strip:
// x[s·W + (k + a)·M + r] with a = 0, 2^j, 3·2^j. Walking one strip down its columns, the cell
// of column k + a is read at steps k, k + a − 2^j, ... and nowhere else, so the strip's last
// ColumnSpan + 1 cells, copied into a ring (contiguous: no cache-set conflicts from the stride
// M), hold everything the chain reads, and x is read from memory once per chain instead of
// once per distinct offset. Each step sums kColumnCell-aligned term ranges, whatever W and M,
// and the sums are added exactly: the result is that of any other traversal over the same
// cells.
void RunColumns(const Chain& chain, std::span<const double> x, const detail::PrefixSums* prefix,
                std::size_t first_strip, std::size_t end_strip, FusedWorker& worker) {
  const std::size_t w = ColumnWidth(chain);
  const Sources src = SourcesOf(chain.stencil, x, prefix);
  const std::size_t big_m = chain.m[0];
  const std::size_t span = ColumnSpan(chain);
  const std::size_t slots = span + 1;
  worker.ring.resize(slots * w);
  if (src.low != nullptr) worker.ring_low.resize(slots * w);
  double* ring = worker.ring.data();
  float* ring_low = src.low != nullptr ? worker.ring_low.data() : nullptr;
  double sums[detail::kMaxChain];
  std::size_t ahead[detail::kMaxChain + 1];  // columns of the streams: 2^j, and 3·2^j below
  std::size_t third[detail::kMaxChain];
  for (std::size_t j = 0; j <= chain.size; ++j) ahead[j] = std::size_t{1} << j;
  for (std::size_t j = 0; j < chain.size; ++j) third[j] = 3 * ahead[j];

  for (std::size_t strip = first_strip; strip < end_strip; ++strip) {
    const std::size_t c0 = strip * w;
    auto column_start = [&](std::size_t p) { return c0 + p * big_m; };
    auto prefetch = [&](std::size_t p) {
      const std::size_t start = column_start(p);
      if (start >= src.size) return;
      const std::size_t end = std::min(src.size, start + w);
      for (std::size_t e = start; e < end; e += 8) __builtin_prefetch(src.values + e);
      if (src.low != nullptr)
        for (std::size_t e = start; e < end; e += 16) __builtin_prefetch(src.low + e);
    };
    std::size_t filled = 0;  // columns copied so far; column p sits in slot p mod slots
    std::size_t fill_slot = 0;
    for (std::size_t p = 0; p < kColumnPrefetch; ++p) prefetch(p);
    std::size_t slot0 = 0;  // slot of column k
    for (std::size_t k = 0; column_start(k) < chain.count[0]; ++k) {
      // Copy the columns up to k + span (those that exist).
      for (; filled <= k + span && column_start(filled) < src.size; ++filled) {
        prefetch(filled + kColumnPrefetch);
        const std::size_t start = column_start(filled);
        const std::size_t len = std::min(w, src.size - start);
        std::memcpy(ring + fill_slot * w, src.values + start, len * sizeof(double));
        if (src.low != nullptr)
          std::memcpy(ring_low + fill_slot * w, src.low + start, len * sizeof(float));
        fill_slot = fill_slot + 1 == slots ? 0 : fill_slot + 1;
      }
      auto slot = [&](std::size_t a) { return slot0 + a >= slots ? slot0 + a - slots : slot0 + a; };
      for (std::size_t r = 0; r < w; r += kColumnCell) {
        const std::size_t c = column_start(k) + r;
        if (c >= chain.count[0]) break;
        auto streams_of = [&]<typename T>(const T* base, std::size_t j0, std::size_t n_jobs) {
          detail::ChainStreams<T> st;
          st.base = base + slot(0) * w + r;
          for (std::size_t j = 0; j < n_jobs; ++j) {
            st.at[j] = base + slot(ahead[j0 + j]) * w + r;
            st.third[j] = base + slot(third[j0 + j]) * w + r;
          }
          st.at[n_jobs] = base + slot(ahead[j0 + n_jobs]) * w + r;
          return st;
        };
        auto run = [&](std::size_t j0, std::size_t n_jobs, std::size_t count) {
          const detail::ChainStreams<float> low =
              src.low != nullptr ? streams_of(ring_low, j0, n_jobs) : detail::ChainStreams<float>{};
          RunChain(chain.stencil, streams_of(ring, j0, n_jobs), low, n_jobs, count, sums);
          for (std::size_t j = 0; j < n_jobs; ++j) worker.sums[chain.first + j0 + j].Add(sums[j]);
        };
        const std::size_t whole = WholeJobs(chain, c, kColumnCell);
        if (whole > 0) run(0, whole, kColumnCell);
        for (std::size_t j = whole; j < chain.size && c < chain.count[j]; ++j)
          run(j, 1, chain.count[j] - c);
      }
      slot0 = slot0 + 1 == slots ? 0 : slot0 + 1;
    }
  }
}

// Runs every job over its term range: the τ with m < kByColumnsMinM tile by tile, each longer
// chain by columns. `jobs` is sorted by (stencil, m). Work is split into items (ranges of tiles,
// ranges of strips) taken by the threads in turn; each thread sums exactly into its own
// ExactSum per job, so the results are the same on any number of threads.
void RunFusedPass(std::span<const double> x, const detail::PrefixSums* prefix,
                  std::vector<FusedJob>& jobs) {
  // Longest chain per stencil, measured: the kernel of the prefix sums with their low parts
  // runs out of vector registers beyond 4 τ (5 or 6 are slower); the others gain up to 8, in
  // both traversals (shorter chains copy wider columns but read x once more each).
  auto longest_chain = [](Stencil stencil) -> std::size_t {
    switch (stencil) {
      case Stencil::kSecond:
      case Stencil::kThird:
      case Stencil::kThirdOfPrefixHi:
        return detail::kMaxChain;
      case Stencil::kThirdOfPrefix:
        return 4;
    }
    return 1;
  };
  std::vector<Chain> chains;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const bool by_columns = ByColumns(jobs[k]);
    const bool extends = !chains.empty() && chains.back().size < longest_chain(jobs[k].stencil) &&
                         chains.back().by_columns == by_columns &&
                         jobs[k - 1].stencil == jobs[k].stencil && jobs[k].m == 2 * jobs[k - 1].m;
    if (!extends) chains.push_back(Chain{jobs[k].stencil, by_columns, k, 0, {}, {}});
    Chain& chain = chains.back();
    chain.m[chain.size] = jobs[k].m;
    chain.count[chain.size] = jobs[k].count;
    ++chain.size;
  }

  // Work items: ranges of strips of each chain traversed by columns (the larger items, first),
  // then up to 64 ranges of tiles.
  struct Item {
    std::size_t chain;  // index into chains, or chains.size() for tiles
    std::size_t begin;
    std::size_t end;
  };
  std::vector<Item> items;
  std::size_t work = 0;  // (tile, τ) pairs, to decide on threads
  std::size_t longest_tiled = 0;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const Chain& chain = chains[c];
    work += chain.size * ((chain.count[0] + kTile - 1) / kTile);
    if (!chain.by_columns) {
      longest_tiled = std::max(longest_tiled, chain.count[0]);
      continue;
    }
    const std::size_t strips = chain.m[0] / ColumnWidth(chain);
    const std::size_t parts = std::min<std::size_t>(strips, 16);
    for (std::size_t p = 0; p < parts; ++p)
      items.push_back({c, p * strips / parts, (p + 1) * strips / parts});
  }
  const std::size_t tiles = (longest_tiled + kTile - 1) / kTile;
  const std::size_t tile_parts = std::min<std::size_t>(64, tiles);
  for (std::size_t p = 0; p < tile_parts; ++p)
    items.push_back({chains.size(), p * tiles / tile_parts, (p + 1) * tiles / tile_parts});

  // Threads only pay off on long records (thread start ~50 µs).
  std::size_t threads = detail::FusedPassThreads();
  if (work < kParallelMinTileJobs) threads = 1;
  threads = std::max<std::size_t>(1, std::min(threads, items.size()));
  std::vector<FusedWorker> workers(threads);
  for (FusedWorker& worker : workers) worker.sums.resize(jobs.size());
  std::atomic<std::size_t> next{0};
  auto work_on = [&](FusedWorker& worker) {
    for (std::size_t i = next++; i < items.size(); i = next++) {
      const Item& item = items[i];
      if (item.chain < chains.size()) {
        RunColumns(chains[item.chain], x, prefix, item.begin, item.end, worker);
      } else {
        RunTiles(chains, x, prefix, item.begin, item.end, worker);
      }
    }
  };
  if (threads == 1) {
    work_on(workers[0]);
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work_on, std::ref(workers[t]));
    work_on(workers[0]);
    for (auto& t : pool) t.join();
  }
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    detail::ExactSum total;
    for (const FusedWorker& worker : workers) total.Add(worker.sums[k]);
    jobs[k].sum = total.total();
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
    return jobs[job_index.at(std::make_pair(stencil, m))].sum;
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
  if (set > 0) return set;
#if defined(__linux__)
  // The cores this process may run on (taskset, cgroup cpusets), not all of the machine's:
  // two threads on one allowed core would only take turns.
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0) {
    const int count = CPU_COUNT(&allowed);
    if (count > 0) return static_cast<std::size_t>(count);
  }
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace detail

}  // namespace gyrolab::reduction::allan
