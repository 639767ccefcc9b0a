#include "gyrolab/io/analysis_input.h"

#include <cmath>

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

// Neumaier-compensated running sum: x_0 = 0, x_{k+1} = x_k + a_k.
std::vector<double> CumulativeSum(const std::vector<double>& a, double factor) {
  std::vector<double> x(a.size() + 1, 0.0);
  double sum = 0.0, c = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double v = a[k] * factor;
    const double t = sum + v;
    c += std::fabs(sum) >= std::fabs(v) ? (sum - t) + v : (v - t) + sum;
    sum = t;
    x[k + 1] = sum + c;
  }
  return x;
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

AnalysisInput PrepareAnalysisInput(const Series& series, DataKind kind, const std::string& unit,
                                   double sample_rate_hz, const std::string& output_unit) {
  if (!(sample_rate_hz > 0) || !std::isfinite(sample_rate_hz)) {
    throw InputError(fmt::format("--rate-hz {}: the sample rate must be a positive number of Hz",
                                 sample_rate_hz));
  }
  if (unit.empty()) {
    throw InputError("--units is required: declare the unit of the samples (one of " +
                     fmt::format("{}", fmt::join(units::UnitNames(InputQuantity(kind)), ", ")) +
                     ")");
  }
  if (series.values.size() < 2) {
    throw InputError(series.source + ": " + std::to_string(series.values.size()) +
                     " sample(s); an analysis needs at least 2");
  }
  AnalysisInput in;
  in.kind = kind;
  in.tau0_s = 1.0 / sample_rate_hz;
  const units::NamedUnit input = Unit(unit, InputQuantity(kind), "--units");
  if (series.si_values && input.si != 1.0) {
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
  in.output_unit = Unit(out_name, RateQuantity(kind), "--output-units");
  const UnitQuantity integrated = IntegratedQuantity(kind);
  in.integrated_unit = *units::FindUnit(integrated == UnitQuantity::kAngle      ? "deg"
                                        : integrated == UnitQuantity::kVelocity ? "m/s"
                                                                                : "s");
  const double tau0 = in.tau0_s;
  const std::vector<double>& v = series.values;
  switch (kind) {
    case DataKind::kRate:
    case DataKind::kSpecificForce:
    case DataKind::kFrequency:
      in.rate.resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) in.rate[k] = v[k] * input.si;
      in.phase = CumulativeSum(in.rate, tau0);
      break;
    case DataKind::kIncrement:
    case DataKind::kVelocityIncrement:
      in.rate.resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) in.rate[k] = v[k] * input.si / tau0;
      in.phase = CumulativeSum(v, input.si);
      break;
    case DataKind::kAngle:
    case DataKind::kPhase:
      in.phase.resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) in.phase[k] = v[k] * input.si;
      in.rate.resize(v.size() - 1);
      for (std::size_t k = 0; k + 1 < v.size(); ++k) {
        in.rate[k] = (in.phase[k + 1] - in.phase[k]) / tau0;
      }
      break;
  }
  return in;
}

}  // namespace gyrolab::io
