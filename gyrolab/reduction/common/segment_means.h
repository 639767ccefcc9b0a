#pragma once
// Means of a record channel over a labelled segment: the plain sample mean, and a position's
// mean current with its standard uncertainty by the method of batch means (the uncertainty
// every static-position reduction gives its position means: six-position, multi-position,
// tumble, four-point tilt, bias stability, linearity, threshold, added weight, vibration
// rectification, centrifuge).
#include <cstddef>
#include <string>
#include <vector>

#include "gyrolab/records/test_record.h"

namespace gyrolab::reduction {

// One position's (segment's) capture current: mean and its uncertainty.
struct PositionMean {
  int position = 0;           // handbook position number (0 when the segment has none)
  std::size_t samples = 0;    // samples in the segment
  double mean_current_A = 0;  // J, A: sample mean of the segment
  double std_current_A = 0;   // sample standard deviation (n − 1), A; NaN for one sample
  double uncertainty_A = 0;   // standard uncertainty of the mean, A (batch means); NaN for one
  std::string label;          // the segment's label
};

// Mean current of `segment` (samples [begin, end) of `current_A`, amperes) with its standard
// uncertainty by the method of batch means: the samples are split into `batches` contiguous
// batches of (nearly) equal size m_k, and
//   u²(J̄) = B/(B − 1) · Σ_k (m_k/n)² (b_k − J̄)²      (= s²(b)/B for equal batches)
// with b_k the batch means and B = batches. For batches much longer than the correlation time
// of the noise (e.g. Gauss-Markov drift) the batch means are nearly independent and u is right
// where σ/√n would be too small. Appends to `quality_flags` when the segment has fewer than
// 2·batches samples (then u = σ/√n, which assumes uncorrelated samples), when it has one
// sample (u = NaN), or when the lag-1 autocorrelation of the batch means exceeds
// −1/B + 2.5/√B (the white-noise mean plus 2.5 standard deviations: batches too short for the
// drift's correlation time, u too small).
// Throws ReductionError when the segment has no samples or a non-finite sample.
PositionMean MeanCurrentOfSegment(const std::vector<double>& current_A,
                                  const records::Segment& segment, int batches,
                                  std::vector<std::string>& quality_flags);

// Sample mean of values[begin, end) of `segment`, summed in sample order and divided by the
// count: (Σ_k v_k)/n; NaN (0/0) for a segment without samples. The segment must lie within
// `values` (asserted).
double MeanOfSegment(const std::vector<double>& values, const records::Segment& segment);

}  // namespace gyrolab::reduction
