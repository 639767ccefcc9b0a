#include "gyrolab/reduction/accel/counting.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::reduction::accel {
namespace {

// Angles within 1 µrad are the same dial position; a dial reads to arc seconds (5 µrad).
constexpr double kSameDwellAngle = 1e-6;

const records::Channel& Channel(const records::TestRecord& record, const std::string& src,
                                const std::string& name, const std::string& column) {
  for (const records::Channel& c : record.readouts) {
    if (c.quantity == name) return c;
  }
  throw InputError(
      fmt::format("{}: no readout channel '{}': add the column {}", src, name, column));
}

// s_b² and T_b of a dwell's batch rates (header).
void BatchScatter(const records::TestRecord& record, const std::vector<double>& n,
                  const records::Segment& s, int batches, CountingDwell& d) {
  const std::size_t samples = s.end - s.begin;
  if (samples < static_cast<std::size_t>(batches) + 1) return;
  std::vector<double> rates;
  double t_b = 0.0;
  for (int b = 0; b < batches; ++b) {
    const std::size_t i0 =
        s.begin + (samples - 1) * static_cast<std::size_t>(b) / static_cast<std::size_t>(batches);
    const std::size_t i1 = s.begin + (samples - 1) * static_cast<std::size_t>(b + 1) /
                                         static_cast<std::size_t>(batches);
    const double dt = record.time_s[i1] - record.time_s[i0];
    rates.push_back((n[i1] - n[i0]) / dt);
    t_b += dt / batches;
  }
  double mean = 0.0;
  for (double r : rates) mean += r / batches;
  double s2 = 0.0;
  for (double r : rates) s2 += (r - mean) * (r - mean) / (batches - 1);
  d.batch_variance = s2;
  d.batch_duration_s = t_b;
  d.batches = batches;
}

}  // namespace

std::string CountingKindName(CountingKind kind) {
  switch (kind) {
    case CountingKind::kVsa:
      return "vsa";
    case CountingKind::kPiga:
      return "piga";
    case CountingKind::kPulse:
      break;
  }
  return "pulse";
}

CountingKind ParseCountingKind(const std::string& name) {
  if (name == "vsa") return CountingKind::kVsa;
  if (name == "piga") return CountingKind::kPiga;
  if (name == "pulse") return CountingKind::kPulse;
  throw InputError("--kind '" + name + "': unknown (known: vsa, piga, pulse)");
}

double CountQuantisationVariance(CountingKind kind) {
  // One counter read at both ends: 2 × 1/12; the VSA's two counters: 4 × 1/12.
  return kind == CountingKind::kVsa ? 1.0 / 3.0 : 1.0 / 6.0;
}

double CountingDwell::Sigma(double v_q) const {
  const double quantisation = v_q / (duration_s * duration_s);
  double noise = 0.0;
  if (batches >= 2 && batch_duration_s > 0) {
    noise = std::max(0.0, batch_variance - v_q / (batch_duration_s * batch_duration_s)) / batches;
  }
  return std::sqrt(quantisation + noise);
}

std::vector<CountingDwell> CountingDwellsFromRecord(const records::TestRecord& record, double g,
                                                    bool tilt_about_pa,
                                                    const CountingRecordOptions& options) {
  Require(options.batches >= 2, "counting record batches", "must be >= 2");
  record.Validate();
  const std::string src = record.source.empty() ? "counting record" : record.source;
  const records::Channel& count =
      Channel(record, src, options.count_channel, "readout_" + options.count_channel + "_si");
  const records::Channel& angle =
      Channel(record, src, options.angle_channel, "readout_head_angle_deg");
  if (record.time_s.empty()) {
    throw InputError(src + ": no time_s column: a count rate needs the sample times");
  }
  if (record.segments.empty()) {
    throw InputError(src + ": no segments: give each dial angle its own position number");
  }
  std::vector<CountingDwell> dwells;
  double largest_count = 0.0;
  for (const records::Segment& s : record.segments) {
    const std::string where = fmt::format("{}: position {} ({})", src, s.position, s.label);
    if (s.end < s.begin + 2) {
      throw InputError(where + ": a dwell needs at least 2 samples (its first and last count)");
    }
    // One dial angle per dwell.
    double lo = angle.values[s.begin], hi = lo;
    for (std::size_t i = s.begin; i < s.end; ++i) {
      lo = std::min(lo, angle.values[i]);
      hi = std::max(hi, angle.values[i]);
      if (i > s.begin && !(record.time_s[i] > record.time_s[i - 1])) {
        throw InputError(
            fmt::format("{}: time_s does not increase at {:.9g} s", where, record.time_s[i]));
      }
    }
    if (hi - lo > kSameDwellAngle) {
      throw InputError(fmt::format(
          "{}: the dial angle changes within the dwell ({:.6g} to {:.6g} deg): give each dial "
          "angle its own position number",
          where, units::DegreesFromRadians(lo), units::DegreesFromRadians(hi)));
    }
    const double a = 0.5 * (lo + hi);
    for (const CountingDwell& prev : dwells) {
      if (std::fabs(std::remainder(prev.angle_rad - a, 2 * kPi)) < kSameDwellAngle) {
        throw InputError(
            fmt::format("{}: dial angle {:.6g} deg duplicates {}: each angle must be measured once",
                        where, units::DegreesFromRadians(a), prev.label));
      }
    }
    // The count over the whole dwell. A step that goes back from the dwell's median step m by
    // more than the threshold plus 2|m| is a counter reset or overflow, not the count.
    const double net = count.values[s.end - 1] - count.values[s.begin];
    std::vector<double> steps;
    for (std::size_t i = s.begin + 1; i < s.end; ++i) {
      steps.push_back(count.values[i] - count.values[i - 1]);
    }
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                     steps.end());
    const double m = steps[steps.size() / 2];
    const double limit = options.reset_threshold_counts + 2.0 * std::fabs(m);
    for (std::size_t i = s.begin + 1; i < s.end; ++i) {
      const double step = count.values[i] - count.values[i - 1];
      const double back = m > 0 ? m - step : (m < 0 ? step - m : std::fabs(step));
      if (back > limit) {
        throw InputError(fmt::format(
            "{}: the count jumps from {:.10g} to {:.10g} at {:.9g} s against the dwell's steady "
            "{:+.4g} counts per sample: a counter reset or overflow (counts decreasing); record "
            "the count without resets",
            where, count.values[i - 1], count.values[i], record.time_s[i], m));
      }
    }
    CountingDwell d;
    d.position = s.position;
    d.angle_rad = a;
    const double sa = std::sin(a), ca = std::cos(a);
    d.specific_force_c =
        tilt_about_pa ? Eigen::Vector3d(g * sa, 0.0, g * ca) : Eigen::Vector3d(g * sa, g * ca, 0.0);
    d.duration_s = record.time_s[s.end - 1] - record.time_s[s.begin];
    d.counts = net;
    BatchScatter(record, count.values, s, options.batches, d);
    d.label = fmt::format("position {} ({:.6g} deg)", s.position, units::DegreesFromRadians(a));
    largest_count = std::max(largest_count, std::fabs(net));
    dwells.push_back(d);
  }
  if (largest_count < 1.0) {
    throw InputError(src +
                     ": no dwell counted a whole count (every dwell is shorter than one count): "
                     "lengthen the dwells (record_s) or use a finer count (encoder, pulse weight)");
  }
  return dwells;
}

double EarthRateAboutIa(double latitude_rad, double angle_rad) {
  return earth::kEarthRate * std::cos(angle_rad - latitude_rad);
}

void CountingOptions::Validate() const {
  if (kind == CountingKind::kPiga) {
    Require(encoder_quantum_rad > 0 && std::isfinite(encoder_quantum_rad),
            "counting encoder_quantum_rad", "must be > 0 for a PIGA");
  }
  Require(nominal_pulse_weight >= 0 && std::isfinite(nominal_pulse_weight),
          "counting nominal_pulse_weight", "must be >= 0");
}

CountingResult ReduceCounting(const std::vector<CountingDwell>& dwells,
                              const CountingOptions& options) {
  options.Validate();
  CountingResult r;
  r.kind = options.kind;
  r.encoder_quantum_rad = options.encoder_quantum_rad;
  r.nominal_pulse_weight = options.nominal_pulse_weight;
  // The count rates as eq 101 "currents": Ṅ = K1 (K0 + a + K2 a² + K3 a³).
  const double v_q = CountQuantisationVariance(options.kind);
  std::vector<ModelFitPoint> points;
  for (const CountingDwell& d : dwells) {
    ModelFitPoint p;
    p.specific_force_c = d.specific_force_c;
    p.current_A = d.Rate();
    p.uncertainty_A = d.Sigma(v_q);
    p.label = d.label;
    points.push_back(p);
    r.rates.push_back(d.Rate());
    r.sigmas.push_back(d.Sigma(v_q));
  }
  ModelFitOptions fo;
  fo.terms = options.terms;
  const ModelFitResult fit = FitModelEquation(points, fo);
  r.K0 = fit.K0;
  r.K1 = fit.K1;
  r.K2 = fit.K2;
  r.K3 = fit.K3;
  r.residuals = fit.residuals_A;
  for (double e : r.residuals) r.linearity = std::max(r.linearity, std::fabs(e / r.K1.value));
  r.chi_square = fit.chi_square;
  r.degrees_of_freedom = fit.degrees_of_freedom;
  r.quality_flags = fit.quality_flags;
  if (r.degrees_of_freedom > 0 && r.chi_square > 4.0 * r.degrees_of_freedom + 10.0) {
    r.quality_flags.push_back(fmt::format(
        "chi^2 {:.3g} for {} degrees of freedom: the residuals exceed the counts' σ (a term not "
        "fitted, or noise slower than a batch)",
        r.chi_square, r.degrees_of_freedom));
  }
  return r;
}

Figures CountingResult::ToFigures() const {
  namespace u = gyrolab::units;
  const double g = u::g0.si(), ug = u::ug.si();
  const auto scaled = [](const Estimate& e, double per_si) {
    return std::pair{e.value * per_si, e.uncertainty * per_si};
  };
  Figures f;
  const auto add = [&f](const std::string& name, std::pair<double, double> v, const char* unit,
                        const char* what) {
    f.push_back({name, v.first, unit, v.second, std::nullopt, what});
  };
  // 1/K1 with σ(1/K1) = σ_K1/K1².
  const Estimate inverse{1.0 / K1.value, K1.uncertainty / (K1.value * K1.value)};
  switch (kind) {
    case CountingKind::kVsa:
      add("scale_factor", scaled(K1, g), "Hz/g", "f1 - f2 per g, K1 (eq 94)");
      add("velocity_per_cycle", scaled(inverse, 1.0 / u::cm.si()), "cm/s",
          "velocity per cycle of f1 - f2, 1/K1");
      break;
    case CountingKind::kPiga:
      add("device_constant", scaled(K1, encoder_quantum_rad), "rad/(m/s)",
          "m l/H: gimbal angle per velocity (eq 100)");
      add("scale_factor", scaled(K1, encoder_quantum_rad * g / u::deg.si()), "deg/s/g",
          "gimbal rate per g, (m l/H) g0");
      break;
    case CountingKind::kPulse:
      add("scale_factor", scaled(K1, g), "pulses/s/g", "net pulse rate per g, K1");
      add("pulse_weight", scaled(inverse, 1.0 / u::cm.si()), "cm/s",
          "velocity increment per pulse, 1/K1");
      if (nominal_pulse_weight > 0) {
        add("scale_factor_error",
            {(K1.value * nominal_pulse_weight - 1.0) / u::ppm.si(),
             K1.uncertainty * nominal_pulse_weight / u::ppm.si()},
            "ppm", "K1 w_nom - 1 (eq 101 dK1)");
      }
      break;
  }
  add("bias", scaled(K0, 1.0 / ug), "ug", "bias K0");
  if (std::isfinite(K2.uncertainty)) {
    add("k2", scaled(K2, g * g / ug), "ug/g^2", "second-order non-linearity K2");
  }
  if (std::isfinite(K3.uncertainty)) {
    add("k3", scaled(K3, g * g * g / ug), "ug/g^3", "third-order non-linearity K3");
  }
  add("linearity", {linearity / ug, kNaN}, "ug", "largest |residual| of the fit, per K1");
  add("chi2_per_dof", {degrees_of_freedom > 0 ? chi_square / degrees_of_freedom : kNaN, kNaN}, "1",
      "chi^2 of the fit per degree of freedom (about 1 when σ is right)");
  return f;
}

std::string CountingResult::Report() const {
  std::string out = fmt::format("counting accelerometer ({}) multi-point tilt: {} dwells\n",
                                CountingKindName(kind), rates.size());
  out += FigureTable(ToFigures());
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction::accel
