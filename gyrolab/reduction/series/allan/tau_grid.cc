#include "gyrolab/reduction/series/allan/tau_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

#include "gyrolab/core/error.h"

namespace gyrolab::reduction::allan {
namespace {

// Clamps a 64-bit count to int (m beyond 2^31 − 1 cannot be requested anyway).
int ToInt(std::int64_t v) {
  return static_cast<int>(std::clamp<std::int64_t>(v, std::numeric_limits<int>::min(),
                                                   std::numeric_limits<int>::max()));
}

// Appends v to the ascending list `out` when allowed and larger than the last entry.
void AppendIfAllowed(Statistic statistic, std::size_t n_phase, std::int64_t v,
                     std::vector<int>& out) {
  if (v > std::numeric_limits<int>::max()) return;
  const int m = static_cast<int>(v);
  if (!IsAllowedAveragingFactor(statistic, n_phase, m)) return;
  if (out.empty() || out.back() < m) out.push_back(m);
}

}  // namespace

int MinAveragingFactor(Statistic statistic) { return statistic == Statistic::kTheo1 ? 10 : 1; }

int MaxAveragingFactor(Statistic statistic, std::size_t n_phase) {
  const auto n = static_cast<std::int64_t>(n_phase);
  switch (statistic) {
    case Statistic::kAdev:
    case Statistic::kHdev:
      return ToInt(n >= 2 ? (n - 2) / 5 : 0);
    case Statistic::kOadev:
    case Statistic::kMdev:
    case Statistic::kTdev:
    case Statistic::kOhdev:
      return ToInt(n >= 1 ? (n - 1) / 4 : 0);
    case Statistic::kTotdev:
      return ToInt(n >= 1 ? (n - 1) / 2 : 0);
    case Statistic::kMtotdev:
    case Statistic::kTtotdev:
    case Statistic::kHtotdev:
      return ToInt(n >= 1 ? (n - 1) / 3 : 0);
    case Statistic::kTheo1: {
      const std::int64_t top = n >= 1 ? n - 1 : 0;
      return ToInt(top - top % 2);
    }
  }
  return 0;
}

bool IsAllowedAveragingFactor(Statistic statistic, std::size_t n_phase, int m) {
  if (m < MinAveragingFactor(statistic) || m > MaxAveragingFactor(statistic, n_phase)) return false;
  return statistic != Statistic::kTheo1 || m % 2 == 0;
}

std::vector<int> AveragingFactors(TauGrid grid, Statistic statistic, std::size_t n_phase,
                                  int per_decade) {
  const std::int64_t top = MaxAveragingFactor(statistic, n_phase);
  std::vector<int> out;
  switch (grid) {
    case TauGrid::kOctave:
      for (std::int64_t m = 1; m <= top; m *= 2) AppendIfAllowed(statistic, n_phase, m, out);
      break;
    case TauGrid::kDecade:
      // 1, 2, 4 times each power of ten.
      for (std::int64_t decade = 1; decade <= top; decade *= 10)
        for (std::int64_t f : {1, 2, 4}) AppendIfAllowed(statistic, n_phase, f * decade, out);
      break;
    case TauGrid::kAll:
      if (n_phase > kMaxAllTauPhasePoints)
        throw ParameterError(fmt::format(
            "AveragingFactors: TauGrid::kAll for N = {} phase points: refused above {} (all-tau "
            "costs O(N^2)); use kOctave, kDecade or kPerDecade",
            n_phase, kMaxAllTauPhasePoints));
      for (std::int64_t m = MinAveragingFactor(statistic); m <= top; ++m)
        AppendIfAllowed(statistic, n_phase, m, out);
      break;
    case TauGrid::kPerDecade: {
      if (per_decade < 1)
        throw ParameterError(fmt::format(
            "AveragingFactors: per_decade = {} for TauGrid::kPerDecade: must be >= 1", per_decade));
      for (int k = 0;; ++k) {
        const double v = std::pow(10.0, static_cast<double>(k) / per_decade);
        if (v > static_cast<double>(top) + 0.5) break;
        auto m = static_cast<std::int64_t>(std::llround(v));
        // Thêo1 needs even m: round to the nearest even value (ties up).
        if (statistic == Statistic::kTheo1) m = 2 * static_cast<std::int64_t>(std::llround(v / 2));
        AppendIfAllowed(statistic, n_phase, m, out);
      }
      break;
    }
    case TauGrid::kExplicit:
      throw ParameterError(
          "AveragingFactors: TauGrid::kExplicit has no list of its own; pass the list to "
          "SelectAveragingFactors or SelectTaus");
  }
  return out;
}

TauSelection SelectAveragingFactors(Statistic statistic, std::size_t n_phase,
                                    std::span<const int> m) {
  TauSelection selection;
  for (int v : m) {
    if (IsAllowedAveragingFactor(statistic, n_phase, v)) {
      selection.m.push_back(v);
    } else {
      selection.dropped.push_back(v);
    }
  }
  std::sort(selection.m.begin(), selection.m.end());
  selection.m.erase(std::unique(selection.m.begin(), selection.m.end()), selection.m.end());
  return selection;
}

TauSelection SelectTaus(Statistic statistic, std::size_t n_phase, double tau0_s,
                        std::span<const double> tau_s) {
  if (!(tau0_s > 0) || !std::isfinite(tau0_s))
    throw ParameterError(fmt::format("SelectTaus: tau0 = {} s: must be finite and > 0", tau0_s));
  std::vector<int> m;
  m.reserve(tau_s.size());
  for (double tau : tau_s) {
    if (!(tau > 0) || !std::isfinite(tau))
      throw ParameterError(fmt::format("SelectTaus: tau = {} s: must be finite and > 0", tau));
    double factor = tau / tau0_s;
    if (statistic == Statistic::kTheo1) factor = 2.0 * std::round(factor / (0.75 * 2.0));
    const double rounded = std::round(factor);
    m.push_back(rounded > std::numeric_limits<int>::max() ? std::numeric_limits<int>::max()
                                                          : static_cast<int>(rounded));
  }
  return SelectAveragingFactors(statistic, n_phase, m);
}

}  // namespace gyrolab::reduction::allan
