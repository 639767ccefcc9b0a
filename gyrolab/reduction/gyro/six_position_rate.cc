// Six-position rate test reduction (declared in six_position_rate.h; eq 47-55).
#include "gyrolab/reduction/gyro/six_position_rate.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/records/six_position.h"
#include "gyrolab/reduction/gyro/rate_test_notes.h"

namespace gyrolab::reduction {
namespace {

// K is undetermined when |J5 − J6| is not larger than this fraction of max(|J5|, |J6|): the
// difference would be rounding (a few 1e-16) amplified, not the earth rate.
constexpr double kMinRelativeCurrentDifference = 1e-12;

// At |cos λ| below this (within 0.2″ of a pole) the horizontal earth rate ω_e cos λ that
// calibrates K vanishes.
constexpr double kMinCosLatitude = 1e-6;

// A segment's orientation matches its handbook position when every component of ia and oa is
// within this of the table's 0/±1 (exact codes give 0; rotations built from right angles 1e-16).
constexpr double kOrientationTolerance = 1e-9;

// One-line description of each figure, in result order.
constexpr std::array<const char*, 6> kNames{"K", "R_OAV", "MU_IA", "MU_SA", "R_SAV", "R_IAV"};
constexpr std::array<const char*, 6> kDescriptions{
    "torquer scale factor (eq 53)",
    "restraint, OA vertical (eq 53)",
    "mass unbalance along IA, drift at 1 local g (eq 54)",
    "mass unbalance along SA, drift at 1 local g (eq 54)",
    "restraint, SA vertical (eq 55)",
    "restraint, IA vertical (eq 55)"};

// Engineering units at the edge (units.h).
double ToDeg(double rad) { return (rad * units::rad).in(units::deg); }
double ToMilliampere(double ampere) { return (ampere * units::A).in(units::mA); }
double ToDegPerHourPerMilliampere(double rad_per_s_per_A) {
  return (rad_per_s_per_A * (units::rad_per_s / units::A)).in(units::deg_per_h_per_mA);
}

}  // namespace

void SixPositionRateOptions::Validate() const {
  Require(!current_channel.empty(), "SixPositionRateOptions.current_channel = ''",
          "must name the readout channel of the capture current");
  Require(batches >= 2, "SixPositionRateOptions.batches = " + std::to_string(batches),
          "must be >= 2 (batch means need at least two batches)");
}

SixPositionRateResult ReduceSixPositionRateTest(const records::TestRecord& record,
                                                const SixPositionRateOptions& options) {
  options.Validate();
  record.Validate();
  const std::vector<double>& current = record.Readout(options.current_channel).values;
  SixPositionRateResult result;

  // Find positions 1-6: each once, in the handbook orientation.
  std::array<const records::Segment*, 6> segment_of{};
  for (const records::Segment& segment : record.segments) {
    const int p = segment.position;
    if (p < 1 || p > records::kSixPositionCount) {
      result.quality_flags.push_back("segment '" + segment.label + "' (position " +
                                     std::to_string(p) + ") is not one of positions 1-6: not used");
      continue;
    }
    const std::size_t index = static_cast<std::size_t>(p - 1);
    if (segment_of[index] != nullptr) {
      throw ReductionError("position " + std::to_string(p) + " appears in two segments ('" +
                           segment_of[index]->label + "' and '" + segment.label +
                           "'); keep one segment per position (merge or renumber them)");
    }
    const records::GyroOrientation expected = records::SixPositionOrientation(p);
    if ((segment.orientation.ia_n - expected.ia_n).cwiseAbs().maxCoeff() > kOrientationTolerance ||
        (segment.orientation.oa_n - expected.oa_n).cwiseAbs().maxCoeff() > kOrientationTolerance) {
      throw ReductionError("segment '" + segment.label + "' is position " + std::to_string(p) +
                           " but its orientation is " +
                           records::OrientationLabel(segment.orientation) + ", not " +
                           records::SixPositionLabel(p) +
                           "; correct the position number or the orientation (or reduce it with "
                           "ReduceMultiPositionRateTest, which takes any orientation)");
    }
    segment_of[index] = &segment;
  }
  std::string missing;
  for (int p = 1; p <= records::kSixPositionCount; ++p) {
    if (segment_of[static_cast<std::size_t>(p - 1)] == nullptr) {
      missing += (missing.empty() ? "" : ", ") + records::SixPositionLabel(p);
    }
  }
  if (!missing.empty()) {
    throw ReductionError("the record lacks position(s) " + missing +
                         "; record the capture current in all six positions");
  }

  // Mean current J_i and its uncertainty u_i in each position.
  Eigen::Matrix<double, 6, 1> J, u;
  for (std::size_t i = 0; i < 6; ++i) {
    result.positions.push_back(
        MeanCurrentOfSegment(current, *segment_of[i], options.batches, result.quality_flags));
    J[static_cast<Eigen::Index>(i)] = result.positions.back().mean_current_A;
    u[static_cast<Eigen::Index>(i)] = result.positions.back().uncertainty_A;
  }

  // Earth rate components: horizontal ω_e cos λ (along north), vertical ω_e sin λ (along up).
  const double latitude = record.site.latitude_rad;
  if (std::fabs(std::cos(latitude)) < kMinCosLatitude) {
    throw ReductionError(fmt::format(
        "latitude {:.6f} deg is at a pole: the horizontal earth rate ω_e cos λ that calibrates K "
        "in positions 5 and 6 vanishes, so K is undetermined; test away from the poles or "
        "calibrate K on a rate table",
        ToDeg(latitude)));
  }
  const Eigen::Vector3d w_ie_n = earth::EarthRateNed(latitude);
  const double w_horizontal = w_ie_n.x();
  const double w_vertical = -w_ie_n.z();

  // Eq 53: K from positions 5 and 6.
  const double difference = J[4] - J[5];  // J5 − J6
  const double scale = std::max(std::fabs(J[4]), std::fabs(J[5]));
  if (difference == 0.0 || std::fabs(difference) <= kMinRelativeCurrentDifference * scale) {
    throw ReductionError(fmt::format(
        "positions 5 and 6 have equal currents (J5 = {} mA, J6 = {} mA): K = 2 ω_e cos λ / "
        "(J5 − J6) is undetermined; check that the current channel is the capture current and "
        "that positions 5 and 6 are IA north and IA south",
        ToMilliampere(J[4]), ToMilliampere(J[5])));
  }
  const double K = 2.0 * w_horizontal / difference;

  // Eq 53-55 as Q = K·(l·J) + c; gradient ∇Q = K·l + (l·J)·∇K, ∇K = K/(J5 − J6)·(0,0,0,0,−1,1).
  using Row = Eigen::Matrix<double, 1, 6>;
  Row grad_K = Row::Zero();
  grad_K[4] = -K / difference;
  grad_K[5] = K / difference;
  const std::array<Row, 5> l{
      (Row() << 0, 0, 0, 0, 0.5, 0.5).finished(),   // R_OAV = K (J5 + J6)/2
      (Row() << -0.5, 0.5, 0, 0, 0, 0).finished(),  // MU_IA = K (J2 − J1)/2
      (Row() << 0, 0, -0.5, 0.5, 0, 0).finished(),  // MU_SA = K (J4 − J3)/2 + ω_e sin λ
      (Row() << 0.5, 0.5, 0, 0, 0, 0).finished(),   // R_SAV = K (J1 + J2)/2
      (Row() << 0, 0, 0.5, 0.5, 0, 0).finished()};  // R_IAV = K (J3 + J4)/2
  const std::array<double, 5> c{0.0, 0.0, w_vertical, 0.0, 0.0};
  Eigen::Matrix<double, 6, 1> value;
  Eigen::Matrix<double, 6, 6> G;
  value[0] = K;
  G.row(0) = grad_K;
  for (std::size_t q = 0; q < 5; ++q) {
    const double lJ = l[q].dot(J.transpose());
    const Eigen::Index row = static_cast<Eigen::Index>(q + 1);
    value[row] = K * lJ + c[q];
    G.row(row) = K * l[q] + lJ * grad_K;
  }

  // First-order propagation of the six independent position uncertainties.
  result.covariance = G * u.cwiseAbs2().asDiagonal() * G.transpose();
  std::array<Estimate*, 6> estimates{&result.K,     &result.R_OAV, &result.MU_IA,
                                     &result.MU_SA, &result.R_SAV, &result.R_IAV};
  for (Eigen::Index i = 0; i < 6; ++i) {
    estimates[static_cast<std::size_t>(i)]->value = value[i];
    estimates[static_cast<std::size_t>(i)]->uncertainty = std::sqrt(result.covariance(i, i));
  }

  // Plausibility notes.
  AddRateTestNotes(K, record.site, result.quality_flags);
  return result;
}

Figures SixPositionRateResult::ToFigures() const {
  const std::array<const Estimate*, 6> estimates{&K, &R_OAV, &MU_IA, &MU_SA, &R_SAV, &R_IAV};
  Figures figures;
  for (std::size_t i = 0; i < 6; ++i) {
    Figure figure;
    figure.name = kNames[i];
    figure.description = kDescriptions[i];
    if (i == 0) {
      figure.value = ToDegPerHourPerMilliampere(estimates[i]->value);
      figure.uncertainty = ToDegPerHourPerMilliampere(estimates[i]->uncertainty);
      figure.unit = "deg/h/mA";
    } else {
      figure.value = units::DegreesPerHourFromSi(estimates[i]->value);
      figure.uncertainty = units::DegreesPerHourFromSi(estimates[i]->uncertainty);
      figure.unit = "deg/h";
    }
    figures.push_back(figure);
  }
  return figures;
}

std::string SixPositionRateResult::Report() const {
  std::string out = "Six-position rate test (Kearfott 1967, eq 53-55)\n";
  out += FigureTable(ToFigures());
  out += "\nposition means\n";
  out += fmt::format("  {:<30} {:>7} {:>14} {:>12} {:>12}\n", "position", "samples", "J [mA]",
                     "std [mA]", "1σ [mA]");
  for (const PositionMean& p : positions) {
    out += fmt::format("  {:<30} {:>7} {:>14.6f} {:>12.6f} {:>12.6f}\n",
                       records::SixPositionLabel(p.position), p.samples,
                       ToMilliampere(p.mean_current_A), ToMilliampere(p.std_current_A),
                       ToMilliampere(p.uncertainty_A));
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
