#include "gyrolab/reduction/gyro/servo.h"

#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::reduction {
namespace {

constexpr std::array<const char*, 5> kServoNames = {"R_IAV", "R_SAVN", "R_SAVS", "MU_IA", "MU_SA"};
constexpr std::array<const char*, 5> kServoDescriptions = {
    "restraint with IA vertical (positions 1, 2)",
    "restraint with SA vertical, IA north (positions 3, 4)",
    "restraint with SA vertical, IA south (positions 5, 6)",
    "mass unbalance along IA, drift at 1 g (positions 3-6)",
    "mass unbalance along SRA, drift at 1 g (positions 1, 2)"};

std::string SegmentWhere(const records::TestRecord& record, const records::Segment& segment) {
  return (record.source.empty() ? std::string("record") : record.source) + ": segment '" +
         segment.label + "'";
}

// Earth rate along IA in servo position p (records/servo_positions.h).
double EarthRateAlongIa(int position, double latitude_rad) {
  const double v = earth::kEarthRate * std::sin(latitude_rad);
  const double h = earth::kEarthRate * std::cos(latitude_rad);
  constexpr std::array<int, 6> kVertical = {1, -1, 0, 0, 0, 0};
  constexpr std::array<int, 6> kHorizontal = {0, 0, 1, 1, -1, -1};
  const auto i = static_cast<std::size_t>(position - 1);
  return kVertical[i] * v + kHorizontal[i] * h;
}

// Design row of a timing: unknowns (R_IAV, R_SAVN, R_SAVS, MU_IA, MU_SA).
Eigen::Matrix<double, 1, 5> DesignRow(int position, double mean_cos) {
  Eigen::Matrix<double, 1, 5> a = Eigen::Matrix<double, 1, 5>::Zero();
  switch (position) {
    case 1:
      a << 1, 0, 0, 0, -1;
      break;
    case 2:
      a << 1, 0, 0, 0, 1;
      break;
    case 3:
      a << 0, 1, 0, mean_cos, 0;
      break;
    case 4:
      a << 0, 1, 0, -mean_cos, 0;
      break;
    case 5:
      a << 0, 0, 1, mean_cos, 0;
      break;
    default:
      a << 0, 0, 1, -mean_cos, 0;
      break;
  }
  return a;
}

}  // namespace

void ServoReductionOptions::Validate() const {
  Require(!angle_channel.empty(), "servo test angle channel", "must name a readout channel");
  Require(precise_angle_rad > 0 && precise_angle_rad < 1.0 && std::isfinite(precise_angle_rad),
          "servo test precise angle", "must be > 0 and below 1 rad (the handbook's is 1°)");
  Require(timings >= 1 && timings <= 100, "servo test timings", "must be 1-100 per position");
}

std::vector<ServoTiming> TimeSegment(const records::TestRecord& record,
                                     const records::Segment& segment,
                                     const std::vector<double>& angle_rad,
                                     const ServoReductionOptions& options) {
  const std::string where = SegmentWhere(record, segment);
  if (segment.end <= segment.begin + 1) {
    throw ReductionError(where + " has fewer than two samples; record the table angle through " +
                         std::to_string(options.timings + 1) + " precise angles");
  }
  for (std::size_t k = segment.begin; k < segment.end; ++k) {
    if (!std::isfinite(angle_rad[k]) || !std::isfinite(record.time_s[k])) {
      throw ReductionError(fmt::format("{} has a non-finite angle or time at sample {}", where, k));
    }
  }
  const double alpha = options.precise_angle_rad;
  const double total = angle_rad[segment.end - 1] - angle_rad[segment.begin];
  const double d = total >= 0 ? 1.0 : -1.0;  // direction of motion
  const double u0 = d * angle_rad[segment.begin];
  const long m0 = static_cast<long>(std::floor(u0 / alpha)) + 1;
  const long m_last = m0 + options.timings;
  if (d * angle_rad[segment.end - 1] < static_cast<double>(m_last) * alpha) {
    throw ReductionError(fmt::format(
        "{}: the table turned {:.6g}° but the timing needs {} precise angles of {:.6g}° after "
        "the first mark; record longer or use a smaller precise_angle",
        where, units::DegreesFromRadians(std::fabs(total)), options.timings + 1,
        units::DegreesFromRadians(alpha)));
  }
  // Crossing time of each mark m0..m_last: first sample at or beyond it, linear interpolation.
  std::vector<double> crossing;
  std::size_t k = segment.begin + 1;
  for (long m = m0; m <= m_last; ++m) {
    const double mark = static_cast<double>(m) * alpha;
    while (k < segment.end && d * angle_rad[k] < mark) ++k;
    const double ua = d * angle_rad[k - 1], ub = d * angle_rad[k];
    const double ta = record.time_s[k - 1], tb = record.time_s[k];
    crossing.push_back(ua >= mark ? ta : ta + (mark - ua) / (ub - ua) * (tb - ta));
  }
  std::vector<ServoTiming> out;
  for (int j = 0; j < options.timings; ++j) {
    ServoTiming t;
    t.position = segment.position % 10;
    t.series = segment.position / 10 == 0 ? 1 : segment.position / 10;
    t.interval_s =
        crossing[static_cast<std::size_t>(j) + 1] - crossing[static_cast<std::size_t>(j)];
    if (!(t.interval_s > 0)) {
      throw ReductionError(
          fmt::format("{}: timing {} has a non-positive interval; the sample "
                      "times must increase",
                      where, j + 1));
    }
    t.table_rate = -d * alpha / t.interval_s;
    t.window_start_rad = d * static_cast<double>(m0 + j) * alpha;
    t.window_end_rad = d * static_cast<double>(m0 + j + 1) * alpha;
    t.mean_cos = (std::sin(t.window_end_rad) - std::sin(t.window_start_rad)) /
                 (t.window_end_rad - t.window_start_rad);
    out.push_back(t);
  }
  return out;
}

ServoTestResult ReduceServoTest(const records::TestRecord& record,
                                const ServoReductionOptions& options) {
  options.Validate();
  record.Validate();
  const std::vector<double>& angle = record.Readout(options.angle_channel).values;
  const std::string source = record.source.empty() ? "record" : record.source;
  if (record.time_s.empty()) {
    throw InputError(source + ": the servo test needs sample times (a time_s column)");
  }
  ServoTestResult result;
  // series → position → segment index
  std::map<int, std::array<int, 6>> layout;
  for (std::size_t i = 0; i < record.segments.size(); ++i) {
    const records::Segment& s = record.segments[i];
    const int position = s.position % 10;
    const int series = s.position < 10 ? 1 : s.position / 10;
    if (s.position < 1 || s.position > 96 || position < 1 || position > 6) {
      throw ReductionError(fmt::format(
          "{}: position {} is not a servo-test position; number segments 1-6 (one series) or "
          "10·series + position (11-16, 21-26, ...)",
          SegmentWhere(record, s), s.position));
    }
    auto [it, inserted] = layout.try_emplace(series);
    if (inserted) it->second.fill(-1);
    int& slot = it->second[static_cast<std::size_t>(position - 1)];
    if (slot >= 0) {
      throw ReductionError(fmt::format("{}: series {} position {} appears twice (also '{}')",
                                       SegmentWhere(record, s), series, position,
                                       record.segments[static_cast<std::size_t>(slot)].label));
    }
    slot = static_cast<int>(i);
  }
  if (layout.empty()) {
    throw ReductionError(source + ": no segments; the record needs the six servo positions");
  }
  double pooled_ss = 0;
  long pooled_dof = 0;
  const double lat = record.site.latitude_rad;
  for (const auto& [series_number, slots] : layout) {
    ServoSeries series;
    series.series = series_number;
    std::vector<ServoTiming> timings;
    for (int p = 1; p <= 6; ++p) {
      const int slot = slots[static_cast<std::size_t>(p - 1)];
      if (slot < 0) {
        throw ReductionError(
            fmt::format("{}: series {} has no position {}; every series needs positions 1-6",
                        source, series_number, p));
      }
      auto segment_timings =
          TimeSegment(record, record.segments[static_cast<std::size_t>(slot)], angle, options);
      double mean = 0;
      for (const auto& t : segment_timings) mean += t.table_rate;
      mean /= static_cast<double>(segment_timings.size());
      series.position_rate[p - 1] = mean;
      for (const auto& t : segment_timings)
        pooled_ss += (t.table_rate - mean) * (t.table_rate - mean);
      pooled_dof += static_cast<long>(segment_timings.size()) - 1;
      timings.insert(timings.end(), segment_timings.begin(), segment_timings.end());
    }
    const auto n = static_cast<Eigen::Index>(timings.size());
    Eigen::MatrixXd A(n, 5);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const ServoTiming& t = timings[static_cast<std::size_t>(i)];
      A.row(i) = DesignRow(t.position, t.mean_cos);
      y(i) = t.table_rate - EarthRateAlongIa(t.position, lat);
    }
    const Eigen::Matrix<double, 5, 5> normal = A.transpose() * A;
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(normal);
    series.values = ldlt.solve(A.transpose() * y);
    const double dof = static_cast<double>(n - 5);
    const double s2 = dof > 0 ? (y - A * series.values).squaredNorm() / dof
                              : std::numeric_limits<double>::quiet_NaN();
    series.covariance = s2 * ldlt.solve(Eigen::Matrix<double, 5, 5>::Identity());
    if (dof <= 0) {
      result.quality_flags.push_back(fmt::format(
          "series {}: one timing per position leaves no residual; uncertainty not determined",
          series_number));
    }
    result.series.push_back(series);
    result.timings.insert(result.timings.end(), timings.begin(), timings.end());
  }
  result.short_term_sigma = pooled_dof > 0 ? std::sqrt(pooled_ss / static_cast<double>(pooled_dof))
                                           : std::numeric_limits<double>::quiet_NaN();
  const auto count = static_cast<double>(result.series.size());
  Eigen::Matrix<double, 5, 1> mean = Eigen::Matrix<double, 5, 1>::Zero();
  for (const auto& s : result.series) mean += s.values / count;
  Eigen::Matrix<double, 5, 1> uncertainty;
  if (result.series.size() >= 2) {
    Eigen::Matrix<double, 5, 1> ss = Eigen::Matrix<double, 5, 1>::Zero();
    for (const auto& s : result.series) ss += (s.values - mean).cwiseAbs2();
    result.day_to_day = (ss / (count - 1)).cwiseSqrt();
    // The larger of the between-series standard error and the within-series one: the first
    // is itself uncertain with few series, the second misses day-to-day changes.
    Eigen::Matrix<double, 5, 1> within = Eigen::Matrix<double, 5, 1>::Zero();
    for (const auto& s : result.series) within += s.covariance.diagonal() / (count * count);
    uncertainty = (result.day_to_day.cwiseAbs2() / count).cwiseMax(within).cwiseSqrt();
  } else {
    result.day_to_day.setConstant(std::numeric_limits<double>::quiet_NaN());
    uncertainty = result.series.front().covariance.diagonal().cwiseSqrt();
    result.quality_flags.push_back(
        "one series only: no day-to-day repeatability; uncertainties from the timing scatter");
  }
  std::array<Estimate*, 5> estimates = {&result.R_IAV, &result.R_SAVN, &result.R_SAVS,
                                        &result.MU_IA, &result.MU_SA};
  for (std::size_t i = 0; i < 5; ++i) {
    *estimates[i] = {mean(static_cast<Eigen::Index>(i)), uncertainty(static_cast<Eigen::Index>(i))};
  }
  return result;
}

Figures ServoTestResult::ToFigures() const {
  const std::array<const Estimate*, 5> estimates = {&R_IAV, &R_SAVN, &R_SAVS, &MU_IA, &MU_SA};
  Figures figures;
  for (std::size_t i = 0; i < 5; ++i) {
    Figure f;
    f.name = kServoNames[i];
    f.value = units::DegreesPerHourFromSi(estimates[i]->value);
    f.uncertainty = units::DegreesPerHourFromSi(estimates[i]->uncertainty);
    f.unit = "deg/h";
    f.description = kServoDescriptions[i];
    figures.push_back(f);
  }
  Figure st;
  st.name = "short_term_sigma";
  st.value = units::DegreesPerHourFromSi(short_term_sigma);
  st.unit = "deg/h";
  st.description = "short-term repeatability: pooled σ of the timings at each position";
  figures.push_back(st);
  if (series.size() >= 2) {
    for (std::size_t i = 0; i < 5; ++i) {
      Figure f;
      f.name = std::string(kServoNames[i]) + "_day_to_day";
      f.value = units::DegreesPerHourFromSi(day_to_day(static_cast<Eigen::Index>(i)));
      f.unit = "deg/h";
      f.description = "day-to-day repeatability: σ over the series";
      figures.push_back(f);
    }
  }
  return figures;
}

std::string ServoTestResult::Report() const {
  std::string out = "six-position servo test\n";
  out += FigureTable(ToFigures());
  out += "servo table rate per position (deg/h), by series:\n";
  out += "  series       (1)         (2)         (3)         (4)         (5)         (6)\n";
  for (const auto& s : series) {
    out += fmt::format("  {:>6}", s.series);
    for (double r : s.position_rate)
      out += fmt::format("  {:>10.5f}", units::DegreesPerHourFromSi(r));
    out += "\n";
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
