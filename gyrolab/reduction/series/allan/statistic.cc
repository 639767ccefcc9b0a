#include "gyrolab/reduction/series/allan/statistic.h"

#include <array>
#include <utility>

namespace gyrolab::reduction::allan {
namespace {

// Every statistic with its key, in enum order.
constexpr std::array<std::pair<Statistic, std::string_view>, 11> kKeys = {{
    {Statistic::kAdev, "adev"},
    {Statistic::kOadev, "oadev"},
    {Statistic::kMdev, "mdev"},
    {Statistic::kTdev, "tdev"},
    {Statistic::kHdev, "hdev"},
    {Statistic::kOhdev, "ohdev"},
    {Statistic::kTotdev, "totdev"},
    {Statistic::kMtotdev, "mtotdev"},
    {Statistic::kTtotdev, "ttotdev"},
    {Statistic::kHtotdev, "htotdev"},
    {Statistic::kTheo1, "theo1"},
}};

}  // namespace

std::string_view StatisticKey(Statistic statistic) {
  for (const auto& [s, key] : kKeys)
    if (s == statistic) return key;
  return "unknown";
}

std::optional<Statistic> ParseStatistic(std::string_view key) {
  for (const auto& [s, k] : kKeys)
    if (k == key) return s;
  return std::nullopt;
}

}  // namespace gyrolab::reduction::allan
