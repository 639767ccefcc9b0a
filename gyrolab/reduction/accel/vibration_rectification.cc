// Vibration-induced error from a shaker record (vibration_rectification.h).
#include "gyrolab/reduction/accel/vibration_rectification.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include <fmt/format.h>
#include <Eigen/Core>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/model_fit.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction::accel {
namespace {

namespace u = gyrolab::units;

std::string Name(const records::Segment& s) {
  return fmt::format("segment {} '{}'", s.position, s.label);
}

double MeanProduct(const std::vector<double>& a, const std::vector<double>& b,
                   const records::Segment& s) {
  double sum = 0;
  for (std::size_t i = s.begin; i < s.end; ++i) sum += a[i] * b[i];
  return sum / static_cast<double>(s.end - s.begin);
}

// Frequency (Hz) from the zero crossings of x over the segment, linearly interpolated.
double ZeroCrossingFrequency(const std::vector<double>& x, const std::vector<double>& t,
                             const records::Segment& s) {
  int crossings = 0;
  double first = 0, last = 0;
  for (std::size_t i = s.begin + 1; i < s.end; ++i) {
    const double a = x[i - 1], b = x[i];
    if ((a < 0) == (b < 0)) continue;
    const double tc = t[i - 1] + (t[i] - t[i - 1]) * (a / (a - b));
    if (crossings == 0) first = tc;
    last = tc;
    ++crossings;
  }
  if (crossings < 3 || !(last > first)) {
    throw ReductionError(fmt::format(
        "{}: the frequency cannot be found ({} zero crossings of the control accelerometer): "
        "record at least two cycles of a sine per segment",
        Name(s), crossings));
  }
  return (crossings - 1) / (2.0 * (last - first));
}

// Largest batch count ≤ limit dividing both the sample count and the cycle count.
int WholeCycleBatches(std::size_t samples, long cycles, int limit) {
  for (int b = limit; b >= 2; --b) {
    if (samples % static_cast<std::size_t>(b) == 0 && cycles % b == 0) return b;
  }
  return 1;
}

// Loss of capture: the current clipped at a limit, i.e. a run of 3 or more consecutive samples
// at its extreme (a sine sampled at 4 or more samples per cycle has at most 2 there).
void CheckCaptured(const std::vector<double>& current, const records::Segment& s) {
  double top = 0;
  for (std::size_t i = s.begin; i < s.end; ++i) top = std::max(top, std::fabs(current[i]));
  std::size_t run = 0, longest = 0, at_top = 0;
  for (std::size_t i = s.begin; i < s.end; ++i) {
    run = std::fabs(current[i]) >= top * (1 - 1e-12) ? run + 1 : 0;
    at_top += run > 0 ? 1 : 0;
    longest = std::max(longest, run);
  }
  if (longest >= 3) {
    throw ReductionError(fmt::format(
        "{}: the current sits at its extreme {:.6g} mA for {} consecutive samples ({} of {}): "
        "the loop lost capture (current or voltage limit, stops); lower the amplitude or drop "
        "the segment",
        Name(s), top / u::mA.si(), longest, at_top, s.end - s.begin));
  }
}

}  // namespace

void VibrationRectificationOptions::Validate() const {
  Require(off_rms > 0 && std::isfinite(off_rms),
          fmt::format("vibration rectification off_rms = {:g} m/s²", off_rms), "must be > 0");
  Require(loop_natural_frequency_hz >= 0 && std::isfinite(loop_natural_frequency_hz),
          fmt::format("loop natural frequency = {:g} Hz", loop_natural_frequency_hz),
          "must be >= 0 (0: no separation)");
  Require(loop_natural_frequency_hz == 0 || (loop_damping_ratio > 0 && loop_damping_ratio < 100),
          fmt::format("loop damping ratio = {:g}", loop_damping_ratio),
          "must be in (0, 100) with a loop natural frequency");
  Require(batches >= 2 && batches <= 1000, fmt::format("batches = {}", batches),
          "must be 2 to 1000");
  Require(cycle_tolerance > 0 && cycle_tolerance < 0.5,
          fmt::format("cycle tolerance = {:g}", cycle_tolerance), "must be in (0, 0.5) cycles");
}

VibrationRectificationResult ReduceVibrationRectification(const records::TestRecord& record,
                                                          const VibrationRectificationOptions& o) {
  o.Validate();
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  const std::vector<double>& current = record.Readout(o.current_channel).values;
  const std::vector<double>* acc[3] = {&record.Readout(o.accel_ia_channel).values,
                                       &record.Readout(o.accel_pa_channel).values,
                                       &record.Readout(o.accel_ha_channel).values};
  if (record.time_s.size() != current.size()) {
    throw InputError(where +
                     ": the record has no sample times (time_s): the vibration "
                     "frequency and the whole cycles need them");
  }
  VibrationRectificationResult r;
  r.gravity = record.site.LocalGravity();

  // Classify the segments; the reference is the first with the vibration off.
  std::vector<RectificationSegment> all;
  const records::Segment* reference = nullptr;
  std::vector<const records::Segment*> dwell;
  for (const records::Segment& s : record.segments) {
    if (s.end - s.begin < 8) {
      throw ReductionError(
          fmt::format("{}: {}: only {} samples; record whole cycles at 4 or "
                      "more samples per cycle",
                      where, Name(s), s.end - s.begin));
    }
    Eigen::Matrix3d P;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) P(i, j) = 2 * MeanProduct(*acc[i], *acc[j], s);
    }
    const double amplitude = std::sqrt(P.trace());
    if (amplitude / std::sqrt(2.0) < o.off_rms) {
      if (reference == nullptr) reference = &s;
      continue;
    }
    RectificationSegment seg;
    seg.position = s.position;
    seg.label = s.label;
    seg.amplitude = amplitude;
    seg.p_ii = P(0, 0);
    seg.p_ip = P(0, 1);
    seg.p_pp = P(1, 1);
    seg.p_hh = P(2, 2);
    const double a2 = amplitude * amplitude;
    seg.axis = seg.p_hh > 0.99 * a2   ? VibrationAxis::kHinge
               : seg.p_pp > 0.99 * a2 ? VibrationAxis::kPendulous
                                      : VibrationAxis::kInPlane;
    seg.angle_rad = std::atan2(seg.p_ip, seg.p_ii);
    if (seg.axis == VibrationAxis::kInPlane && seg.p_hh > 1e-3 * a2) {
      r.quality_flags.push_back(
          fmt::format("{}: {:.2g} of the vibration's mean square along HA (not in the IA-PA plane)",
                      Name(s), seg.p_hh / a2));
    }
    int strongest = 0;
    for (int i = 1; i < 3; ++i)
      if (P(i, i) > P(strongest, strongest)) strongest = i;
    const double f = ZeroCrossingFrequency(*acc[strongest], record.time_s, s);
    const double duration = (record.time_s[s.end - 1] - record.time_s[s.begin]) *
                            static_cast<double>(s.end - s.begin) /
                            static_cast<double>(s.end - s.begin - 1);
    const double cycles = f * duration;
    if (std::fabs(cycles - std::round(cycles)) > o.cycle_tolerance || std::round(cycles) < 2) {
      throw ReductionError(fmt::format(
          "{}: {}: holds {:.3f} cycles of {:.6g} Hz, not a whole number: the mean current "
          "rectifies only over whole cycles; record a whole number of cycles (record_s · f "
          "integer) or trim the segment",
          where, Name(s), cycles, f));
    }
    seg.frequency_hz = std::round(cycles) / duration;
    CheckCaptured(current, s);
    all.push_back(seg);
    dwell.push_back(&s);
  }
  if (reference == nullptr) {
    throw ReductionError(fmt::format(
        "{}: no segment with the vibration off (control accelerometer rms < {:g} m/s²): record "
        "a zero-vibration reference segment (the zero-frequency value of the current)",
        where, o.off_rms));
  }
  if (all.empty()) {
    throw ReductionError(where + ": no vibration dwell: record at least one sine dwell");
  }

  // Segment means; σ from batch means of whole cycles.
  const auto mean_of = [&](const records::Segment& s, long cycles) {
    const int b = WholeCycleBatches(s.end - s.begin, cycles, o.batches);
    if (b < 2) {
      r.quality_flags.push_back(Name(s) + ": no whole-cycle batches: no σ");
      const PositionMean m = MeanCurrentOfSegment(current, s, 2, r.quality_flags);
      return Estimate{m.mean_current_A, std::nan("")};
    }
    const PositionMean m = MeanCurrentOfSegment(current, s, b, r.quality_flags);
    return Estimate{m.mean_current_A, m.uncertainty_A};
  };
  r.reference_current = mean_of(*reference, static_cast<long>(reference->end - reference->begin));
  const double iref = r.reference_current.value;
  if (!(std::fabs(iref) > 0)) {
    throw ReductionError(where +
                         ": the reference current is zero: mount the accelerometer IA "
                         "vertical (1 g steady input)");
  }
  const double scale = r.gravity / iref;  // m/s² per A
  for (std::size_t k = 0; k < all.size(); ++k) {
    RectificationSegment& seg = all[k];
    const records::Segment& s = *dwell[k];
    const double duration = static_cast<double>(s.end - s.begin) *
                            (record.time_s[s.end - 1] - record.time_s[s.begin]) /
                            static_cast<double>(s.end - s.begin - 1);
    seg.current = mean_of(s, std::lround(seg.frequency_hz * duration));
    seg.error.value = (seg.current.value - iref) * scale;
    seg.error.uncertainty =
        std::hypot(seg.current.uncertainty, r.reference_current.uncertainty) * std::fabs(scale);
    if (seg.axis != VibrationAxis::kInPlane) {
      seg.cross_axis = 100.0 * seg.error.value * u::g0.si() / (seg.amplitude * seg.amplitude);
    }
  }
  r.segments = all;

  // Largest in-plane error; largest cross-axis coefficients.
  for (std::size_t k = 0; k < all.size(); ++k) {
    const int i = static_cast<int>(k);
    const double e = std::fabs(all[k].error.value);
    if (all[k].axis == VibrationAxis::kInPlane) {
      if (r.max_segment < 0 || e > std::fabs(all[r.max_segment].error.value)) r.max_segment = i;
    } else if (all[k].axis == VibrationAxis::kPendulous) {
      if (r.max_cross_pa < 0 ||
          std::fabs(all[k].cross_axis) > std::fabs(all[r.max_cross_pa].cross_axis))
        r.max_cross_pa = i;
    } else if (r.max_cross_ha < 0 ||
               std::fabs(all[k].cross_axis) > std::fabs(all[r.max_cross_ha].cross_axis)) {
      r.max_cross_ha = i;
    }
  }

  // Separation fit over the reference and the in-plane dwells: Ī_k = Ī_0 + ΔE_k / scale.
  std::vector<int> rows;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k].axis == VibrationAxis::kInPlane) rows.push_back(static_cast<int>(k));
  if (rows.empty()) return r;
  r.separated = o.loop_natural_frequency_hz > 0;
  bool odd = false;
  for (int k : rows)
    odd = odd || std::fabs(all[k].p_ip) > 1e-3 * all[k].amplitude * all[k].amplitude;
  const auto design = [&](bool separated, std::vector<std::string>& names_out) {
    names_out = {"reference current"};
    if (separated) {
      names_out.insert(names_out.end(), {"c_nl (flat, Θ = 0)", "c_dm (|h|², Θ = 0)"});
      if (odd) names_out.insert(names_out.end(), {"c_tr (Re h, Θ = 45°)", "c_ae (flat, Θ = 45°)"});
    } else {
      names_out.push_back("even part (Θ = 0)");
      if (odd) names_out.push_back("odd part (Θ = 45°)");
    }
    const Eigen::Index n = static_cast<Eigen::Index>(rows.size()) + 1;
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(names_out.size()));
    X(0, 0) = 1;
    for (Eigen::Index i = 1; i < n; ++i) {
      const RectificationSegment& seg =
          all[static_cast<std::size_t>(rows[static_cast<std::size_t>(i - 1)])];
      X(i, 0) = 1;
      const double even = 0.5 * seg.p_ii / scale, odd_part = 0.5 * seg.p_ip / scale;
      if (separated) {
        const double rr = seg.frequency_hz / o.loop_natural_frequency_hz;
        const std::complex<double> h =
            1.0 / std::complex<double>(1 - rr * rr, 2 * o.loop_damping_ratio * rr);
        X(i, 1) = even;
        X(i, 2) = even * std::norm(h);
        if (odd) {
          X(i, 3) = odd_part * h.real();
          X(i, 4) = odd_part;
        }
      } else {
        X(i, 1) = even;
        if (odd) X(i, 2) = odd_part;
      }
    }
    return X;
  };
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size()) + 1;
  Eigen::VectorXd y(n), sigma(n);
  y[0] = iref;
  sigma[0] = r.reference_current.uncertainty;
  for (Eigen::Index i = 1; i < n; ++i) {
    const RectificationSegment& seg =
        all[static_cast<std::size_t>(rows[static_cast<std::size_t>(i - 1)])];
    y[i] = seg.current.value;
    sigma[i] = seg.current.uncertainty;
  }
  std::vector<std::string> names;
  LinearFit fit;
  if (r.separated) {
    try {
      fit = FitLinear(design(true, names), y, sigma, names,
                      where + ": vibration-induced error separation",
                      "dwell at Θ = 0 and ±45° at frequencies below, at and above the loop "
                      "resonance");
    } catch (const ReductionError& e) {
      // Too few frequencies to tell the flat parts from the loop-shaped ones: the sums only.
      r.separated = false;
      r.quality_flags.push_back(std::string("no separation by frequency: ") + e.what());
    }
  }
  if (!r.separated) {
    try {
      fit = FitLinear(design(false, names), y, sigma, names,
                      where + ": vibration-induced error (even and odd parts)",
                      "dwell at Θ = 0 and at ±45°");
    } catch (const ReductionError& e) {
      // One mounting angle: as the handbook says, one position cannot tell the causes apart.
      r.quality_flags.push_back(std::string("no separation (per-dwell errors only): ") + e.what());
      return r;
    }
  }
  const auto estimate = [&](Eigen::Index j) {
    return Estimate{fit.parameters[j], std::sqrt(fit.covariance(j, j))};
  };
  r.nonlinearity = estimate(1);
  if (r.separated) {
    r.demagnetizing = estimate(2);
    if (odd) {
      r.torque_rectification = estimate(3);
      r.anisoelastic = estimate(4);
    }
  } else if (odd) {
    r.torque_rectification = estimate(2);
  }
  r.chi_square = fit.chi_square;
  r.degrees_of_freedom = fit.degrees_of_freedom;
  if (fit.unweighted) r.quality_flags.push_back("no segment σ (noise-free record): unweighted fit");
  return r;
}

Figures VibrationRectificationResult::ToFigures() const {
  const double ug = u::ug.si(), ug_g2 = u::ug_per_g2.si();
  Figures f;
  f.push_back({"reference_current",
               reference_current.value / u::mA.si(),
               "mA",
               reference_current.uncertainty / u::mA.si(),
               {},
               "mean current, vibration off"});
  for (const RectificationSegment& s : segments) {
    f.push_back(
        {fmt::format("error_{}", s.position),
         s.error.value / ug,
         "ug",
         s.error.uncertainty / ug,
         {},
         fmt::format("induced error: {:g} g at {:g} Hz, Θ {:.1f}°", s.amplitude / u::g0.si(),
                     s.frequency_hz, u::DegreesFromRadians(s.angle_rad))});
  }
  if (max_segment >= 0) {
    const RectificationSegment& s = segments[static_cast<std::size_t>(max_segment)];
    f.push_back({"max_error",
                 s.error.value / ug,
                 "ug",
                 s.error.uncertainty / ug,
                 {},
                 "largest induced error (in-plane dwells)"});
    f.push_back({"max_error_pt10k",
                 1e4 * s.error.value / gravity,
                 "parts in 10000",
                 1e4 * s.error.uncertainty / gravity,
                 {},
                 "largest induced error of 1 g"});
    f.push_back({"max_error_frequency",
                 s.frequency_hz,
                 "Hz",
                 std::nan(""),
                 {},
                 "frequency of the largest induced error"});
  }
  const auto add = [&](const char* name, const Estimate& e, const char* what) {
    if (std::isfinite(e.value)) {
      f.push_back({name, e.value / ug_g2, "ug/g2", e.uncertainty / ug_g2, {}, what});
    }
  };
  add(separated ? "c_nl" : "c_even", nonlinearity,
      separated ? "eq 101 rectification (K2 + 3 K3 g), flat" : "even part c_nl + c_dm");
  add("c_dm", demagnetizing, "demagnetizing rectification, at h = 1");
  add(separated ? "c_tr" : "c_odd", torque_rectification,
      separated ? "torque rectification (the hang-off per g), at h = 1" : "odd part c_tr + c_ae");
  add("c_ae", anisoelastic, "anisoelastic m (C1 - C2)/l");
  const auto cross = [&](const char* name, int i, const char* what) {
    if (i < 0) return;
    const RectificationSegment& s = segments[static_cast<std::size_t>(i)];
    const double k = 100.0 * u::g0.si() / (s.amplitude * s.amplitude);
    f.push_back({name, s.cross_axis, "%/g", s.error.uncertainty * k, {}, what});
  };
  cross("cross_axis_pa", max_cross_pa, "largest cross-axis error, vibration along PA");
  cross("cross_axis_ha", max_cross_ha, "largest cross-axis error, vibration along HA");
  return f;
}

std::string VibrationRectificationResult::Report() const {
  std::string out = fmt::format(
      "Vibration-induced error (handbook pp. 62-63): {} dwells, steady input {:.5f} m/s²\n",
      segments.size(), gravity);
  out += fmt::format("  {:>4}  {:>9}  {:>8}  {:>7}  {:>12}  {:>10}\n", "pos", "axis", "f Hz", "A g",
                     "dE ug", "± ug");
  for (const RectificationSegment& s : segments) {
    const char* axis = s.axis == VibrationAxis::kInPlane     ? "in-plane"
                       : s.axis == VibrationAxis::kPendulous ? "PA"
                                                             : "HA";
    out += fmt::format("  {:>4}  {:>9}  {:>8.6g}  {:>7.4g}  {:>12.6g}  {:>10.3g}\n", s.position,
                       axis, s.frequency_hz, s.amplitude / u::g0.si(), s.error.value / u::ug.si(),
                       s.error.uncertainty / u::ug.si());
  }
  out += FigureTable(ToFigures());
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction::accel
