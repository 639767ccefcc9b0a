#pragma once
// The statistics of the Allan-variance family (NIST SP 1065, Riley 2008, ch. 5) as one enum
// shared by the deviation kernels (deviations.h), the τ grids (tau_grid.h), the equivalent
// degrees of freedom and confidence bounds (confidence.h) and noise identification
// (noise_id.h). Keys are the lower-case names Stable32 and allantools use.
#include <optional>
#include <string_view>

namespace gyrolab::reduction::allan {

enum class Statistic {
  kAdev,     // Allan deviation, non-overlapping (SP 1065 eq 6, 7)
  kOadev,    // overlapping Allan deviation (eq 11)
  kMdev,     // modified Allan deviation (eq 14)
  kTdev,     // time deviation, τ/√3 · MDEV (eq 15)
  kHdev,     // Hadamard deviation, non-overlapping (eq 17, 18)
  kOhdev,    // overlapping Hadamard deviation (eq 20)
  kTotdev,   // total deviation (eq 25)
  kMtotdev,  // modified total deviation (eq 27)
  kTtotdev,  // time total deviation, τ/√3 · MTOTDEV (eq 28)
  kHtotdev,  // Hadamard total deviation (eq 29)
  kTheo1,    // Thêo1 (eq 30), τ = 0.75·m·τ0, even m
};

// The key of `statistic`: "adev", "oadev", "mdev", "tdev", "hdev", "ohdev", "totdev",
// "mtotdev", "ttotdev", "htotdev", "theo1".
std::string_view StatisticKey(Statistic statistic);

// The statistic whose key is `key` (exact, lower case), or nullopt for an unknown key.
std::optional<Statistic> ParseStatistic(std::string_view key);

}  // namespace gyrolab::reduction::allan
