#pragma once
// Averaging factors m (τ = m·τ0) at which to evaluate the Allan family, as Stable32 chooses
// them, with the largest m Stable32 allows each statistic.
//
// Grids (N = n_phase phase points):
//   kOctave     m = 1, 2, 4, 8, ...
//   kDecade     m = 1, 2, 4, 10, 20, 40, 100, 200, 400, 1000, ...
//   kAll        every m from the smallest to the largest allowed. O(N²) work for the O(N)
//               statistics, so refused above kMaxAllTauPhasePoints. (Stable32's "All Tau"
//               thins the list at large m: step floor(m/D) + 1 with D between 35 and 71 in
//               the reference files. That thinning is not reproduced; pass such a list to
//               SelectAveragingFactors.)
//   kPerDecade  m = round(10^(k/per_decade)), k = 0, 1, ..., duplicates removed
//   kExplicit   a caller's list: use SelectAveragingFactors or SelectTaus.
// Thêo1 keeps the even m of the grid with 10 ≤ m (SP 1065 eq 30: m even, 10 ≤ m ≤ N − 1);
// its decade grid is 10, 20, 40, 100, 200, 400, 1000, ... (Stable32 prints 202 and 998 for
// 200 and 1000 on PHASE.DAT: it picks them from its thinned all-τ list).
//
// Largest m (MaxAveragingFactor), read off the Stable32 reference files (last m printed and
// first m of a grid left out, for N = 1001 ... 556990):
//   ADEV, HDEV                      floor((N − 2)/5)   (equivalently m < (N − 1)/5)
//   OADEV, MDEV, TDEV, OHDEV        floor((N − 1)/4)
//   TOTDEV                          floor((N − 1)/2)
//   MTOTDEV, TTOTDEV, HTOTDEV       floor((N − 1)/3)   (HTOTDEV: no reference beyond m = 256
//                                                       of N = 1001; its definition's limit)
//   Thêo1                           N − 1, even
// These are Stable32's choices of where a point is still worth printing; the deviations in
// deviations.h are defined further out (TermCount ≥ 1).
#include <cstddef>
#include <span>
#include <vector>

#include "gyrolab/reduction/series/allan/statistic.h"

namespace gyrolab::reduction::allan {

enum class TauGrid { kOctave, kDecade, kAll, kPerDecade, kExplicit };

// Largest N for which AveragingFactors accepts TauGrid::kAll.
inline constexpr std::size_t kMaxAllTauPhasePoints = 1'000'000;

// The m kept for a statistic, ascending and without duplicates, and the requested m that were
// dropped (outside [MinAveragingFactor, MaxAveragingFactor], or odd for Thêo1), in the order
// they were requested.
struct TauSelection {
  std::vector<int> m;
  std::vector<int> dropped;
};

// Smallest m Stable32 uses: 10 for Thêo1, else 1.
int MinAveragingFactor(Statistic statistic);

// Largest m Stable32 uses for N = n_phase phase points (table above); below
// MinAveragingFactor when N is too short for any.
int MaxAveragingFactor(Statistic statistic, std::size_t n_phase);

// True when Stable32 would evaluate `statistic` at m for N = n_phase phase points.
bool IsAllowedAveragingFactor(Statistic statistic, std::size_t n_phase, int m);

// The grid's m for `statistic` and N = n_phase, ascending. per_decade (≥ 1) is used by
// kPerDecade only. Throws ParameterError for kExplicit, for kPerDecade with per_decade < 1,
// and for kAll with n_phase > kMaxAllTauPhasePoints (naming the O(N²) cost and the grids to
// use instead). An N too short for the statistic gives an empty list.
std::vector<int> AveragingFactors(TauGrid grid, Statistic statistic, std::size_t n_phase,
                                  int per_decade = 0);

// An explicit list of averaging factors: the allowed ones (ascending, unique) and the dropped.
TauSelection SelectAveragingFactors(Statistic statistic, std::size_t n_phase,
                                    std::span<const int> m);

// An explicit list of averaging times τ (s): each is rounded to the nearest m, m = τ/τ0
// (Thêo1: τ/(0.75·τ0), rounded to the nearest even m), then selected as above. Throws
// ParameterError for τ0 ≤ 0 or a τ that is not finite and > 0.
TauSelection SelectTaus(Statistic statistic, std::size_t n_phase, double tau0_s,
                        std::span<const double> tau_s);

}  // namespace gyrolab::reduction::allan
