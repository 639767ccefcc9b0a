// Segment means (declared in segment_means.h).
#include "gyrolab/reduction/common/segment_means.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"

namespace gyrolab::reduction {

PositionMean MeanCurrentOfSegment(const std::vector<double>& current_A,
                                  const records::Segment& segment, int batches,
                                  std::vector<std::string>& quality_flags) {
  PositionMean mean;
  mean.position = segment.position;
  mean.label = segment.label;
  const std::size_t n = segment.end > segment.begin ? segment.end - segment.begin : 0;
  mean.samples = n;
  if (n == 0) {
    throw ReductionError("segment '" + segment.label +
                         "' has no samples; record the capture current in that position "
                         "(or remove the segment)");
  }
  GYROLAB_ASSERT(segment.end <= current_A.size());
  const double* x = current_A.data() + segment.begin;

  // Sample mean and standard deviation, from deviations d_i = x_i − x_0 (shifted data: exact
  // for a constant segment, and no cancellation when the noise is tiny against the mean).
  const double x0 = x[0];
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) {
      throw ReductionError("segment '" + segment.label + "' has a non-finite current at sample " +
                           std::to_string(segment.begin + i) +
                           "; remove or replace the sample before reducing");
    }
    sum += x[i] - x0;
  }
  const double n_d = static_cast<double>(n);
  const double mean_deviation = sum / n_d;
  mean.mean_current_A = x0 + mean_deviation;
  double squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (x[i] - x0) - mean_deviation;
    squares += d * d;
  }
  mean.std_current_A = n > 1 ? std::sqrt(squares / (n_d - 1.0)) : kNaN;

  const std::size_t b = static_cast<std::size_t>(batches);
  if (n == 1) {
    quality_flags.push_back("segment '" + segment.label +
                            "' has 1 sample: its mean has no uncertainty estimate");
    mean.uncertainty_A = kNaN;
    return mean;
  }
  if (n < 2 * b) {
    // Too few samples for batches of at least two: fall back to σ/√n.
    quality_flags.push_back(fmt::format(
        "segment '{}' has {} samples, fewer than 2·batches = {}: its uncertainty is σ/√n, which "
        "assumes uncorrelated samples",
        segment.label, n, 2 * b));
    mean.uncertainty_A = mean.std_current_A / std::sqrt(n_d);
    return mean;
  }

  // Batch means over B contiguous batches; the first n mod B batches have one sample more.
  std::vector<double> batch_mean(b);
  std::vector<double> weight(b);
  std::size_t start = 0;
  for (std::size_t k = 0; k < b; ++k) {
    const std::size_t size = n / b + (k < n % b ? 1 : 0);
    // Batch means as deviations from x_0, like the mean.
    double batch_sum = 0.0;
    for (std::size_t i = start; i < start + size; ++i) batch_sum += x[i] - x0;
    batch_mean[k] = batch_sum / static_cast<double>(size);
    weight[k] = static_cast<double>(size) / n_d;
    start += size;
  }
  // u² = B/(B−1) Σ w_k² (b_k − J̄)², and the lag-1 autocorrelation of the batch means.
  const double b_d = static_cast<double>(b);
  double variance = 0.0, c0 = 0.0, c1 = 0.0;
  for (std::size_t k = 0; k < b; ++k) {
    const double d = batch_mean[k] - mean_deviation;
    variance += weight[k] * weight[k] * d * d;
    c0 += d * d;
    if (k + 1 < b) c1 += d * (batch_mean[k + 1] - mean_deviation);
  }
  mean.uncertainty_A = std::sqrt(variance * b_d / (b_d - 1.0));
  const double lag1 = c0 > 0.0 ? c1 / c0 : 0.0;
  const double lag1_limit = -1.0 / b_d + 2.5 / std::sqrt(b_d);
  if (lag1 > lag1_limit) {
    quality_flags.push_back(fmt::format(
        "segment '{}': batch means have lag-1 autocorrelation {:.2f} (> {:.2f}): the drift is "
        "correlated over a batch ({} samples) and the uncertainty is likely too small; record "
        "longer or use fewer batches",
        segment.label, lag1, lag1_limit, n / b));
  }
  return mean;
}

double MeanOfSegment(const std::vector<double>& values, const records::Segment& segment) {
  GYROLAB_ASSERT(segment.begin <= segment.end && segment.end <= values.size());
  double sum = 0;
  for (std::size_t k = segment.begin; k < segment.end; ++k) sum += values[k];
  return sum / static_cast<double>(segment.end - segment.begin);
}

}  // namespace gyrolab::reduction
