#include "gyrolab/io/analysis_input.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "gyrolab/core/error.h"

namespace gyrolab::io {
namespace {

using units::UnitQuantity;

UnitQuantity InputQuantity(DataKind kind) {
  switch (kind) {
    case DataKind::kRate:
      return UnitQuantity::kAngularRate;
    case DataKind::kAngle:
    case DataKind::kIncrement:
      return UnitQuantity::kAngle;
    case DataKind::kSpecificForce:
      return UnitQuantity::kAcceleration;
    case DataKind::kVelocityIncrement:
      return UnitQuantity::kVelocity;
    case DataKind::kPhase:
      return UnitQuantity::kTime;
    case DataKind::kFrequency:
      return UnitQuantity::kDimensionless;
  }
  return UnitQuantity::kDimensionless;
}

UnitQuantity RateQuantity(DataKind kind) {
  switch (kind) {
    case DataKind::kRate:
    case DataKind::kAngle:
    case DataKind::kIncrement:
      return UnitQuantity::kAngularRate;
    case DataKind::kSpecificForce:
    case DataKind::kVelocityIncrement:
      return UnitQuantity::kAcceleration;
    default:
      return UnitQuantity::kDimensionless;
  }
}

UnitQuantity IntegratedQuantity(DataKind kind) {
  switch (kind) {
    case DataKind::kRate:
    case DataKind::kAngle:
    case DataKind::kIncrement:
      return UnitQuantity::kAngle;
    case DataKind::kSpecificForce:
    case DataKind::kVelocityIncrement:
      return UnitQuantity::kVelocity;
    default:
      return UnitQuantity::kTime;
  }
}

units::NamedUnit Unit(const std::string& name, UnitQuantity quantity, const char* option) {
  const auto unit = units::FindUnit(name);
  if (!unit || unit->quantity != quantity) {
    throw InputError(fmt::format("{} {}: {}; this data kind takes one of: {}", option, name,
                                 unit ? "measures another quantity" : "unknown unit",
                                 fmt::join(units::UnitNames(quantity), ", ")));
  }
  return *unit;
}

void CheckSampleRate(double sample_rate_hz) {
  if (!(sample_rate_hz > 0) || !std::isfinite(sample_rate_hz)) {
    throw InputError(fmt::format("--rate-hz {}: the sample rate must be a positive number of Hz",
                                 sample_rate_hz));
  }
}

}  // namespace

DataKind ParseDataKind(const std::string& name) {
  if (name == "rate") return DataKind::kRate;
  if (name == "angle") return DataKind::kAngle;
  if (name == "increment") return DataKind::kIncrement;
  if (name == "specific-force") return DataKind::kSpecificForce;
  if (name == "velocity-increment") return DataKind::kVelocityIncrement;
  if (name == "phase") return DataKind::kPhase;
  if (name == "frequency") return DataKind::kFrequency;
  throw InputError("--data " + name +
                   ": unknown data kind; declare one of rate, angle, increment, specific-force, "
                   "velocity-increment, phase, frequency");
}

AnalysisUnits ResolveAnalysisUnits(DataKind kind, const std::string& unit,
                                   const std::string& output_unit) {
  if (unit.empty()) {
    throw InputError("--units is required: declare the unit of the samples (one of " +
                     fmt::format("{}", fmt::join(units::UnitNames(InputQuantity(kind)), ", ")) +
                     ")");
  }
  AnalysisUnits u;
  u.input = Unit(unit, InputQuantity(kind), "--units");
  // Output units: named, or the defaults of the header.
  std::string out_name = output_unit;
  if (out_name.empty()) {
    switch (kind) {
      case DataKind::kRate:
      case DataKind::kSpecificForce:
      case DataKind::kFrequency:
        out_name = unit;
        break;
      case DataKind::kAngle:
      case DataKind::kIncrement:
        out_name = "deg/h";
        break;
      case DataKind::kVelocityIncrement:
        out_name = "m/s2";
        break;
      case DataKind::kPhase:
        out_name = "1";
        break;
    }
  }
  u.output = Unit(out_name, RateQuantity(kind), "--output-units");
  const UnitQuantity integrated = IntegratedQuantity(kind);
  u.integrated = *units::FindUnit(integrated == UnitQuantity::kAngle      ? "deg"
                                  : integrated == UnitQuantity::kVelocity ? "m/s"
                                                                          : "s");
  return u;
}

double ResolveSampleRate(double given_hz, const TimingReport* timing, const std::string& source) {
  double rate_hz = given_hz;
  if (rate_hz == 0.0 && timing != nullptr && timing->nominal_period_s > 0) {
    rate_hz = 1.0 / timing->nominal_period_s;
  }
  if (rate_hz == 0.0) {
    throw InputError(source + ": no time column, so give the sample rate with --rate-hz");
  }
  CheckSampleRate(rate_hz);
  return rate_hz;
}

std::string ApplyGapPolicy(const TimingReport& timing, std::span<const double> time_s,
                           GapPolicy policy, const std::string& source, bool record) {
  if (timing.clean()) return "";
  const std::string what = source + ": " + timing.Describe(time_s);
  if (policy == GapPolicy::kRefuse) {
    throw InputError(what +
                     (record ? "; select one segment with --record-segment N, or"
                             : "; repair the record, cut it at the gap, or") +
                     " pass --gaps ignore");
  }
  return what + " (analysed as equally spaced: --gaps ignore)";
}

AnalysisInput LoadAnalysisInput(const std::string& path, const SeriesReadOptions& read,
                                const AnalysisOptions& options) {
  // What can be checked before reading: units, a given sample rate.
  ResolveAnalysisUnits(options.kind, options.unit, options.output_unit);
  if (options.sample_rate_hz != 0.0) ResolveSampleRate(options.sample_rate_hz, nullptr, path);
  const Series series = ReadSeries(path, read);
  std::vector<std::string> notes;
  std::optional<TimingReport> timing;
  if (!series.time_s.empty()) {
    timing = CheckTiming(series.time_s);
    if (auto note = ApplyGapPolicy(*timing, series.time_s, options.gaps, path,
                                   read.format == SeriesFormat::kRecord);
        !note.empty()) {
      notes.push_back(std::move(note));
    }
  }
  const double rate_hz =
      ResolveSampleRate(options.sample_rate_hz, timing ? &*timing : nullptr, path);
  AnalysisInput in =
      PrepareAnalysisInput(series, options.kind, options.unit, rate_hz, options.output_unit);
  in.notes = std::move(notes);
  return in;
}

PhaseIntegrator::PhaseIntegrator(DataKind kind, double input_si, double tau0_s, std::string source)
    : integrates_(kind != DataKind::kAngle && kind != DataKind::kPhase),
      rate_type_(kind == DataKind::kRate || kind == DataKind::kSpecificForce ||
                 kind == DataKind::kFrequency),
      si_(input_si),
      tau0_s_(tau0_s),
      source_(std::move(source)) {}

void PhaseIntegrator::RejectSample(std::size_t index, double value) const {
  throw InputError(fmt::format(
      "{}: sample {} = {} is not finite, or beyond ±{:g} in SI, where the variances overflow; "
      "check --format, --scale and --units",
      source_, index, value, kMaxAnalysableSi));
}

void PhaseIntegrator::Convert(std::span<double> v) {
  const std::size_t first = converted_;
  converted_ += v.size();
  if (!integrates_) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      const double x = v[k] * si_;
      if (!(std::fabs(x) <= kMaxAnalysableSi)) RejectSample(first + k, v[k]);
      v[k] = x;
    }
    return;
  }
  // Neumaier-compensated running sum: x_{k+1} = x_k + a_k with the rounding error of every
  // add carried, so x keeps its digits over 1e9 samples.
  double sum = sum_, c = compensation_;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double s = v[k] * si_;
    if (!(std::fabs(s) <= kMaxAnalysableSi)) RejectSample(first + k, v[k]);
    const double a = rate_type_ ? s * tau0_s_ : s;
    const double t = sum + a;
    c += std::fabs(sum) >= std::fabs(a) ? (sum - t) + a : (a - t) + sum;
    sum = t;
    v[k] = sum + c;
  }
  sum_ = sum;
  compensation_ = c;
}

AnalysisInput PrepareAnalysisInput(const Series& series, DataKind kind, const std::string& unit,
                                   double sample_rate_hz, const std::string& output_unit) {
  CheckSampleRate(sample_rate_hz);
  const AnalysisUnits u = ResolveAnalysisUnits(kind, unit, output_unit);
  if (series.values.size() < 2) {
    throw InputError(series.source + ": " + std::to_string(series.values.size()) +
                     " sample(s); an analysis needs at least 2");
  }
  if (series.si_values && u.input.si != 1.0) {
    // A record's truth channel is SI by the format: the declared unit must say so.
    std::string si_name;
    for (const std::string_view name : units::UnitNames(InputQuantity(kind))) {
      if (units::FindUnit(name)->si == 1.0) {
        si_name = std::string(name);
        break;
      }
    }
    throw InputError(fmt::format(
        "--units {}: {} channel '{}' holds SI values; declare --units {} (and choose the "
        "reported unit with --output-units)",
        unit, series.source, series.column, si_name));
  }
  AnalysisInput in;
  in.kind = kind;
  in.tau0_s = 1.0 / sample_rate_hz;
  in.output_unit = u.output;
  in.integrated_unit = u.integrated;
  const double si = u.input.si;
  const double tau0 = in.tau0_s;
  const std::vector<double>& v = series.values;
  // x through the integrator the streamed path uses.
  PhaseIntegrator integrator(kind, si, tau0, series.source);
  const std::size_t lead = integrator.leading_zero() ? 1 : 0;
  in.phase.resize(v.size() + lead);
  std::copy(v.begin(), v.end(), in.phase.begin() + static_cast<long>(lead));
  integrator.Convert(std::span<double>(in.phase).subspan(lead));
  switch (kind) {
    case DataKind::kRate:
    case DataKind::kSpecificForce:
    case DataKind::kFrequency:
      in.rate.resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) in.rate[k] = v[k] * si;
      break;
    case DataKind::kIncrement:
    case DataKind::kVelocityIncrement:
      in.rate.resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) in.rate[k] = v[k] * si / tau0;
      break;
    case DataKind::kAngle:
    case DataKind::kPhase:
      in.rate.resize(v.size() - 1);
      for (std::size_t k = 0; k + 1 < v.size(); ++k) {
        in.rate[k] = (in.phase[k + 1] - in.phase[k]) / tau0;
      }
      break;
  }
  return in;
}

}  // namespace gyrolab::io
