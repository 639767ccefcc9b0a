#include "gyrolab/reduction/gyro/vibration_drift.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

// Mean of v over [b, e) with σ from the scatter of `batches` equal batch means.
Estimate BatchMean(const std::vector<double>& v, std::size_t b, std::size_t e, int batches) {
  const std::size_t n = e - b, m = static_cast<std::size_t>(batches);
  double sum = 0;
  for (std::size_t k = b; k < e; ++k) sum += v[k];
  const double mean = sum / static_cast<double>(n);
  const std::size_t per = n / m;
  std::vector<double> means(m, 0.0);
  for (std::size_t j = 0; j < m; ++j) {
    for (std::size_t k = 0; k < per; ++k) means[j] += v[b + j * per + k];
    means[j] /= static_cast<double>(per);
  }
  double bm = 0;
  for (double x : means) bm += x;
  bm /= static_cast<double>(m);
  double ss = 0;
  for (double x : means) ss += (x - bm) * (x - bm);
  return {mean, std::sqrt(ss / static_cast<double>(m - 1) / static_cast<double>(m))};
}

}  // namespace

VibrationDriftResult ReduceVibrationDrift(const records::TestRecord& record,
                                          const VibrationDriftOptions& o) {
  Require(std::isfinite(o.scale_factor) && o.scale_factor > 0, "vibration drift scale_factor",
          "must be > 0 rad/s per A (from the six-position rate test)");
  Require(o.batches >= 2, "vibration drift batches", "must be >= 2");
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  const auto& current = record.Readout(o.current_channel).values;
  const auto& ai = record.Readout(o.accel_ia_channel).values;
  const auto& as = record.Readout(o.accel_sa_channel).values;
  std::vector<double> product(ai.size());
  for (std::size_t k = 0; k < ai.size(); ++k) product[k] = ai[k] * as[k];

  auto segment_drift = [&](const records::Segment& s) {
    if (s.end - s.begin < static_cast<std::size_t>(2 * o.batches)) {
      throw ReductionError(
          fmt::format("{}: segment '{}' has {} samples, fewer than 2 per batch "
                      "({} batches); record longer",
                      where, s.label, s.end - s.begin, o.batches));
    }
    const Estimate i = BatchMean(current, s.begin, s.end, o.batches);
    return Estimate{o.scale_factor * i.value, o.scale_factor * i.uncertainty};
  };

  const records::Segment* ref = nullptr;
  for (const auto& s : record.segments)
    if (s.position == o.reference_position) ref = &s;
  if (ref == nullptr) {
    throw ReductionError(
        fmt::format("{}: missing position {} (the vibration-off reference); "
                    "number the reference segment {} or pass its position",
                    where, o.reference_position, o.reference_position));
  }
  VibrationDriftResult res;
  res.reference_drift = segment_drift(*ref);
  const double q_ref = MeanOfSegment(product, *ref);
  // The drift's σ floor: 1e-15 rad/s (2e-10 °/h) keeps the weights finite for noise-free runs.
  constexpr double kFloor = 1e-15;
  auto weight = [&](const Estimate& e) {
    const double sigma = std::max(e.uncertainty, kFloor);
    return 1.0 / (sigma * sigma);
  };
  // Weighted straight line D_k = D_0 + S q_k over every segment, the reference at q = 0:
  // independent segment errors (the differences ΔD_k share the reference and are not).
  double sw = weight(res.reference_drift), sq = 0, sqq = 0, sd = sw * res.reference_drift.value,
         sqd = 0;
  for (const auto& s : record.segments) {
    if (&s == ref) continue;
    VibrationDriftLevel level;
    level.position = s.position;
    level.label = s.label;
    level.level = MeanOfSegment(product, s) - q_ref;
    double sai = 0, sas = 0;
    for (std::size_t k = s.begin; k < s.end; ++k) {
      sai += ai[k] * ai[k];
      sas += as[k] * as[k];
    }
    level.rms_ia = std::sqrt(sai / static_cast<double>(s.end - s.begin));
    level.rms_sa = std::sqrt(sas / static_cast<double>(s.end - s.begin));
    level.drift = segment_drift(s);
    level.drift_change = {level.drift.value - res.reference_drift.value,
                          std::hypot(level.drift.uncertainty, res.reference_drift.uncertainty)};
    const double w = weight(level.drift);
    sw += w;
    sq += w * level.level;
    sqq += w * level.level * level.level;
    sd += w * level.drift.value;
    sqd += w * level.level * level.drift.value;
    res.levels.push_back(std::move(level));
  }
  if (res.levels.empty()) {
    throw ReductionError(where +
                         ": no vibration level besides the reference; record at least "
                         "one segment with the vibration on");
  }
  // q below 1e-6 (m/s²)², a vibration of ~0.1 mg along both axes, leaves nothing to fit S to.
  double largest = 0;
  for (const auto& l : res.levels) largest = std::max(largest, std::fabs(l.level));
  const double det = sw * sqq - sq * sq;
  if (!(det > 0) || largest < 1e-6) {
    throw ReductionError(where +
                         ": the vibration has no mean product a_i·a_s along IA and SA; "
                         "mount the gyro with the vibration axis between IA and SA "
                         "(e.g. 45°)");
  }
  res.coefficient = {(sw * sqd - sq * sd) / det, std::sqrt(sw / det)};
  const double d0 = (sqq * sd - sq * sqd) / det;
  {
    const double r = (res.reference_drift.value - d0) * std::sqrt(weight(res.reference_drift));
    res.chi_square += r * r;
  }
  for (const auto& l : res.levels) {
    const double r =
        (l.drift.value - d0 - res.coefficient.value * l.level) * std::sqrt(weight(l.drift));
    res.chi_square += r * r;
  }
  res.degrees_of_freedom = static_cast<int>(res.levels.size()) - 1;  // n + 1 segments, 2 unknowns
  const double dof = res.degrees_of_freedom;
  if (dof > 0 && res.chi_square > dof + 5 * std::sqrt(2 * dof)) {
    res.quality_flags.push_back(fmt::format(
        "the drift change is not proportional to <a_i a_s> (chi2 {:.3g} for {} dof): a "
        "frequency-dependent response (bearing resonance, eq 74) or rectification (eq 77)",
        res.chi_square, res.degrees_of_freedom));
  }
  return res;
}

Figures VibrationDriftResult::ToFigures() const {
  const double d = u::deg_per_h.si(), g2 = u::g0.si() * u::g0.si();
  Figures out;
  out.push_back({"drift_off", reference_drift.value / d, "deg/h", reference_drift.uncertainty / d,
                 std::nullopt, "drift with the vibration off (earth rate and g terms included)"});
  for (const auto& l : levels) {
    out.push_back({fmt::format("drift_change_{}", l.position), l.drift_change.value / d, "deg/h",
                   l.drift_change.uncertainty / d, std::nullopt,
                   fmt::format("{}: drift change from the vibration-off reference", l.label)});
    out.push_back({fmt::format("vibration_level_{}", l.position), l.level / g2, "g2", std::nan(""),
                   std::nullopt, "<a_i a_s> of the control accelerometer"});
  }
  out.push_back({"anisoelastic_coefficient_fit", coefficient.value / u::deg_per_h_per_g2.si(),
                 "deg/h/g2", coefficient.uncertainty / u::deg_per_h_per_g2.si(), std::nullopt,
                 "S fitted to drift change vs <a_i a_s> (eq 73, 75)"});
  return out;
}

std::string VibrationDriftResult::Report() const {
  return "drift change under vibration\n" + FigureTable(ToFigures()) +
         fmt::format("chi2 = {:.4g} with {} degrees of freedom\n", chi_square, degrees_of_freedom) +
         QualityFlagText(quality_flags);
}

}  // namespace gyrolab::reduction
