#pragma once
// The handbook's description of gyro drift (Kearfott 1967, pp. 29-32, eq 63-64): for a drift
// record sampled every Δt (rate, rad/s, with earth rate already removed),
//
//   mean μ, standard deviation σ = sqrt(Σ(x_i − μ)²/(n − 1))                      (eq 63)
//   fractions of points within ±0.674σ, ±1σ, ±2σ, ±3σ of μ (Gaussian: 50, 68.3, 95.4, 99.7 %)
//   maximum spread max − min
//   integrated drift = ∫ ω dt over the interval (final minus initial position, excluding earth
//   rate), and the integrated drift rate = integrated drift / interval
//   short-term (1 h) and long-term (8 h) drift: the same figures over consecutive windows
//   day-to-day drift: the change of the mean between runs separated by cold restarts
//   RSS of independent error sources σ_rss = sqrt(Σ σ_i²)                          (eq 64)
#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace gyrolab::reduction::drift {

struct DriftStatistics {
  std::size_t samples = 0;
  double duration_s = 0.0;  // samples · Δt
  double mean = 0.0;        // rate unit of the input
  double sigma = 0.0;       // eq 63 (n − 1); NaN for one sample
  double minimum = 0.0, maximum = 0.0;
  double spread = 0.0;                 // maximum − minimum
  double integrated_drift = 0.0;       // Σ x_i Δt (rectangle rule), rate unit × s
  double integrated_drift_rate = 0.0;  // integrated_drift / duration_s
  // Fraction of samples with |x − μ| ≤ kσ for k = 0.674, 1, 2, 3.
  std::array<double, 4> fraction_within{};
};

inline constexpr std::array<double, 4> kSigmaMultiples = {0.674, 1.0, 2.0, 3.0};
// The Gaussian expectation of fraction_within (handbook p. 30: 50 %, 68.3 %, 95.4 %, 99.7 %).
inline constexpr std::array<double, 4> kGaussianFractions = {0.49976, 0.682689, 0.954500, 0.997300};

// Throws InputError for an empty record or non-finite samples, ParameterError for Δt ≤ 0.
DriftStatistics DescribeDrift(std::span<const double> rate, double sample_period_s);

// The statistics of consecutive windows of `window_s` (a trailing partial window is
// dropped): short-term drift with window 3600 s, long-term with 8·3600 s.
std::vector<DriftStatistics> DescribeWindows(std::span<const double> rate, double sample_period_s,
                                             double window_s);

// Samples per window of `window_s` at `sample_period_s` (rounded; ≥ 2 or ParameterError).
std::size_t WindowSamples(double window_s, double sample_period_s);

// The samples [first, first + count) of an interval [start_s, end_s) of a record of `samples`
// samples every `sample_period_s`, times from the record start: sample i covers
// [i·Δt, (i+1)·Δt), so first = round(start/Δt), end = round(end/Δt). Throws InputError when
// end ≤ start, start < 0, the interval runs past the record (end > n·Δt by more than Δt/2) or
// holds no sample.
struct SampleRange {
  std::size_t first = 0, count = 0;
};
SampleRange IntervalSamples(double start_s, double end_s, double sample_period_s,
                            std::size_t samples);

// DescribeDrift and DescribeWindows of a record that arrives in chunks (a file larger than
// memory), in three passes over the record in order:
//   1. compensated sums, minimum and maximum (and the finiteness check) of the whole record
//      and of every window;
//   2. Σ(x − μ)² with each window's own μ;
//   3. the counts within ±kσ with each window's own σ.
// Each figure is computed with DescribeDrift's arithmetic in DescribeDrift's order, so the
// results are the in-memory ones bit for bit. Memory: a few numbers per window, none per
// sample. Window means are final after pass 1 (batch means need no more passes).
class DriftStatisticsStream {
 public:
  static constexpr int kPasses = 3;
  // `samples` in the record; windows of `window_samples[j]` samples each (WindowSamples);
  // `intervals`: sample ranges (IntervalSamples) described each as one record.
  DriftStatisticsStream(std::size_t samples, double sample_period_s,
                        std::vector<std::size_t> window_samples = {},
                        const std::vector<SampleRange>& intervals = {});
  // The next chunk of the record; the whole record, in order, once per pass.
  void Add(std::span<const double> chunk);
  // Closes a pass (ParameterError when it did not see `samples` samples).
  void EndPass();
  int passes_done() const { return passes_done_; }
  // After kPasses passes (means and sums: after one).
  DriftStatistics Whole() const;
  std::vector<DriftStatistics> Windows(std::size_t which) const;
  DriftStatistics Interval(std::size_t which) const;  // = DescribeDrift of its samples

 private:
  struct Moments {
    std::size_t n = 0;
    double sum = 0.0, compensation = 0.0, minimum = 0.0, maximum = 0.0;
    double mean = 0.0, squares = 0.0, sigma = 0.0;
    std::array<std::size_t, 4> inside{};
  };
  struct WindowSet {
    std::size_t first = 0;  // sample where the first window starts
    std::size_t length = 0;
    std::vector<Moments> windows;
  };
  void AddRange(Moments& m, std::span<const double> x, std::size_t first, bool check) const;
  DriftStatistics Statistics(const Moments& m) const;

  std::size_t samples_;
  double sample_period_s_;
  std::vector<WindowSet> sets_;  // sets_[0]: the whole record; then windows, then intervals
  std::size_t window_sets_ = 0;
  std::size_t position_ = 0;
  int passes_done_ = 0;
};

// Day-to-day drift from the means of runs separated by cold restarts: the standard
// deviation of the run means (n − 1) and the largest change between successive runs.
struct DayToDay {
  std::size_t runs = 0;
  double sigma_of_means = 0.0;
  double max_successive_change = 0.0;
  double total_spread = 0.0;  // max − min of the run means
};
DayToDay DescribeDayToDay(std::span<const double> run_means);

// σ_rss = sqrt(Σ σ_i²) of independent error sources (eq 64).
double RootSumSquare(std::span<const double> sigmas);

}  // namespace gyrolab::reduction::drift
