// gyrolab drift --input FILE [--input FILE2 …] --data KIND --units U [--rate-hz F]
//               [--latitude DEG (--ia DIR | --ia-azimuth DEG [--ia-elevation DEG])]
//               [--interval START:END …] [--max-lag S] [--window S] [--signature-cycle S
//               [--slew-period S] [--anisoelastic-limit X]] [--stream] [--chunk-size SIZE]
//               [--memory-limit SIZE] [--json] [--out DIR]
// The handbook's drift description (pp. 29-32, eq 63-65) of one or more drift runs.
#include <unistd.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/jobs/series/rate_stream.h"
#include "gyrolab/reduction/series/drift/autocorrelation.h"
#include "gyrolab/reduction/series/drift/drift_signature.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"
#include "output.h"
#include "series_options.h"

namespace gyrolab::cli {
namespace {

namespace d = gyrolab::reduction::drift;

struct DriftCli {
  SeriesCli series;
  double latitude_deg = std::nan("");
  std::string ia;
  double ia_azimuth_deg = std::nan(""), ia_elevation_deg = std::nan("");
  std::vector<std::string> interval_text;
  std::vector<std::pair<double, double>> intervals;  // START, END, s from the record start
  double max_lag_s = std::nan("");                   // NaN: ChooseMaxLag's default
  double short_term_s = units::hour.si(), long_term_s = 8 * units::hour.si();  // p. 29
  std::vector<double> rss;
  std::vector<double> biasing_fractions = {0.683, 0.954};  // p. 31: one and two T_c
  reduction::drift::SignatureOptions signature;            // cycle_s = 0 (below): no diagnosis
  StreamCli stream;
  std::string out;
  bool json = false;
};

Figure F(std::string name, double value, std::string unit, std::string description) {
  return {std::move(name), value, std::move(unit), std::nan(""), {}, std::move(description)};
}

// The figure's suffix of a biasing fraction: its whole percent ("68" for 0.683, "95" for 0.954).
std::string BiasingName(double fraction) {
  return std::to_string(static_cast<int>(std::floor(100 * fraction + 1e-9)));
}

// Earth-rate removal: the component along the input axis at the site (0 when not asked for).
// The input axis is a named direction (--ia) or azimuth/elevation (--ia-azimuth,
// --ia-elevation: earth_rate.h AxisFromAzimuthElevation).
double EarthRateAlongIa(const DriftCli& o, bool gyro, std::vector<std::string>& notes) {
  const bool angles = !std::isnan(o.ia_azimuth_deg);
  if (o.ia.empty() && !angles && std::isnan(o.latitude_deg)) return 0.0;
  if (!gyro) throw InputError("--latitude/--ia remove earth rate: gyro data only");
  if ((o.ia.empty() && !angles) || std::isnan(o.latitude_deg)) {
    throw InputError(
        "earth-rate removal needs both --latitude DEG and --ia DIRECTION (or --ia-azimuth DEG "
        "[--ia-elevation DEG])");
  }
  if (!(o.latitude_deg >= -90 && o.latitude_deg <= 90)) {
    throw InputError("--latitude must be within [-90, 90] degrees north");
  }
  Eigen::Vector3d axis;
  std::string name = o.ia;
  if (angles) {
    const double el = std::isnan(o.ia_elevation_deg) ? 0.0 : o.ia_elevation_deg;
    axis = earth::AxisFromAzimuthElevation((o.ia_azimuth_deg * units::deg).si(),
                                           (el * units::deg).si());
    name = fmt::format("azimuth {:g} deg, elevation {:g} deg", o.ia_azimuth_deg, el);
  } else {
    const auto named = ParseDirectionNed(o.ia);
    if (!named) {
      throw InputError("--ia " + o.ia +
                       ": use N, E, S, W, Up or Down (or --ia-azimuth DEG --ia-elevation DEG)");
    }
    axis = *named;
  }
  const double we = earth::EarthRateAlong(axis, (o.latitude_deg * units::deg).si());
  notes.push_back(
      fmt::format("earth rate {:.6g} deg/h along IA {} removed", we / units::deg_per_h.si(), name));
  return we;
}

// "START:END" → seconds; InputError naming the option when malformed.
std::pair<double, double> ParseInterval(const std::string& text) {
  const auto colon = text.find(':');
  double start = 0.0, end = 0.0;
  std::size_t used_start = 0, used_end = 0;
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    start = std::stod(a, &used_start);
    end = std::stod(b, &used_end);
    if (used_start != a.size() || used_end != b.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("--interval " + text +
                     ": give START:END in seconds from the record start, e.g. 0:3600");
  }
  if (!std::isfinite(start) || !std::isfinite(end) || !(end > start)) {
    throw InputError("--interval " + text + ": END must be after START");
  }
  if (start < 0) throw InputError("--interval " + text + ": START must be ≥ 0 s");
  return {start, end};
}

// The figure-name tag of an interval: "0_to_3600s" ('.' of a fraction written 'p').
std::string IntervalTag(const std::pair<double, double>& iv) {
  std::string tag = fmt::format("{:g}_to_{:g}s", iv.first, iv.second);
  for (char& c : tag) {
    if (c == '.') c = 'p';
    if (c == '+') c = '_';
  }
  return tag;
}

std::vector<d::SampleRange> IntervalRanges(const DriftCli& o, double tau0_s, std::size_t samples,
                                           const std::string& path) {
  std::vector<d::SampleRange> ranges;
  for (const auto& [start, end] : o.intervals) {
    try {
      ranges.push_back(d::IntervalSamples(start, end, tau0_s, samples));
    } catch (const InputError& e) {
      throw InputError(path + ": --" + e.what());
    }
  }
  return ranges;
}

// What a run's figures are made of, by the in-memory or the streamed path (the same numbers).
struct RunStatistics {
  d::DriftStatistics whole;
  std::vector<double> batch_means;  // of 20 batches (records of ≥ 40 samples)
  // Short- and long-term windows, for the windows the record is long enough for.
  std::vector<std::pair<std::string, std::vector<d::DriftStatistics>>> windows;
  std::vector<double> psi;                    // autocorrelation (eq 65), lags 0 … max lag
  std::vector<d::DriftStatistics> intervals;  // per --interval
  std::size_t samples = 0;
};

// The autocorrelation's largest lag (autocorrelation.h ChooseMaxLag), with a note when capped.
std::size_t MaxLag(const DriftCli& o, std::size_t samples, double tau0_s, const std::string& path,
                   std::vector<std::string>& notes) {
  const d::LagChoice lag = d::ChooseMaxLag(samples, tau0_s, o.max_lag_s);
  if (lag.capped) {
    notes.push_back(fmt::format("{}: --max-lag {:g} s capped at half the record, {} lags ({:g} s)",
                                path, o.max_lag_s, lag.lags,
                                static_cast<double>(lag.lags) * tau0_s));
  }
  return lag.lags;
}

// The window lengths, s, of a record of `duration_s`: 20 batches, then short and long term.
std::vector<std::pair<std::string, double>> RunWindows(const DriftCli& o, double duration_s,
                                                       std::size_t samples, const std::string& path,
                                                       std::vector<std::string>& notes) {
  std::vector<std::pair<std::string, double>> windows;
  if (samples >= 40) windows.emplace_back("batch", duration_s / 20.0 * (1.0 - 1e-12));
  for (const auto& [name, window] : {std::pair<std::string, double>{"short_term", o.short_term_s},
                                     std::pair<std::string, double>{"long_term", o.long_term_s}}) {
    if (duration_s < window) {
      notes.push_back(
          fmt::format("{}: record of {:.0f} s is shorter than the {} window of {:.0f} s", path,
                      duration_s, name, window));
      continue;
    }
    windows.emplace_back(name, window);
  }
  return windows;
}

void SplitWindows(RunStatistics& r, const std::vector<std::pair<std::string, double>>& names,
                  const std::function<std::vector<d::DriftStatistics>(std::size_t)>& windows) {
  for (std::size_t j = 0; j < names.size(); ++j) {
    auto w = windows(j);
    if (names[j].first == "batch") {
      for (const auto& b : w) r.batch_means.push_back(b.mean);
    } else {
      r.windows.emplace_back(names[j].first, std::move(w));
    }
  }
}

RunStatistics InMemoryRun(const DriftCli& o, const io::AnalysisInput& in, const std::string& path,
                          std::vector<std::string>& notes) {
  RunStatistics r;
  r.samples = in.rate.size();
  r.whole = d::DescribeDrift(in.rate, in.tau0_s);
  const auto names = RunWindows(o, r.whole.duration_s, r.samples, path, notes);
  SplitWindows(r, names, [&](std::size_t j) {
    return d::DescribeWindows(in.rate, in.tau0_s, names[j].second);
  });
  r.psi = d::Autocorrelation(in.rate, MaxLag(o, r.samples, in.tau0_s, path, notes));
  for (const d::SampleRange& iv : IntervalRanges(o, in.tau0_s, r.samples, path)) {
    r.intervals.push_back(
        d::DescribeDrift(std::span<const double>(in.rate).subspan(iv.first, iv.count), in.tau0_s));
  }
  return r;
}

// The same in bounded memory: three passes over the file (jobs/series/rate_stream.h).
RunStatistics StreamedRun(const DriftCli& o, const jobs::RateStream& in, double earth_rate,
                          const std::string& path, std::vector<std::string>& notes) {
  RunStatistics r;
  r.samples = in.size();
  const double duration_s = static_cast<double>(r.samples) * in.tau0_s();
  const auto names = RunWindows(o, duration_s, r.samples, path, notes);
  std::vector<std::size_t> lengths;
  for (const auto& [name, window] : names) lengths.push_back(d::WindowSamples(window, in.tau0_s()));
  jobs::StreamedDrift streamed = jobs::DescribeDriftStream(
      in, earth_rate, lengths, MaxLag(o, r.samples, in.tau0_s(), path, notes),
      IntervalRanges(o, in.tau0_s(), r.samples, path));
  r.intervals = std::move(streamed.intervals);
  r.whole = streamed.whole;
  SplitWindows(r, names, [&](std::size_t j) { return std::move(streamed.windows[j]); });
  r.psi = std::move(streamed.psi);
  return r;
}

int RunDrift(const DriftCli& o) {
  std::vector<std::string> notes;
  Figures figures;
  nlohmann::json runs = nlohmann::json::array();
  std::vector<double> run_means;
  std::string unit_name;
  // Progress on a terminal only (nothing when piped).
  const bool progress = isatty(STDERR_FILENO) != 0;
  for (const auto& path : o.series.inputs) {
    const bool streamed = ShouldStream(o.stream, o.series, path, kDriftInMemoryBytesPerSample);
    if (progress) {
      std::cerr << "gyrolab drift: " << path << (streamed ? " (streamed: 3 passes) …\r" : " …\r")
                << std::flush;
    }
    if (streamed && o.signature.cycle_s > 0) {
      throw InputError(path +
                       ": --signature-cycle diagnoses the record in memory, and this one is "
                       "streamed; drop --stream or raise --memory-limit");
    }
    std::optional<io::AnalysisInput> loaded;
    std::optional<jobs::RateStream> stream;
    RunStatistics r;
    units::NamedUnit output_unit, integrated_unit;
    double tau0_s = 0.0;
    bool gyro = false;
    if (streamed) {
      const jobs::RateStream& in = stream.emplace(
          path, ReadOptionsOf(o.series), AnalysisOptionsOf(o.series), StreamOptionsOf(o.stream));
      notes.insert(notes.end(), in.notes().begin(), in.notes().end());
      const double we = EarthRateAlongIa(o, in.is_gyro(), notes);
      r = StreamedRun(o, in, we, path, notes);
      output_unit = in.output_unit();
      integrated_unit = in.integrated_unit();
      tau0_s = in.tau0_s();
      gyro = in.is_gyro();
    } else {
      io::AnalysisInput& in = loaded.emplace(LoadAnalysisInput(o.series, path));
      notes.insert(notes.end(), in.notes.begin(), in.notes.end());
      if (const double we = EarthRateAlongIa(o, in.is_gyro(), notes); we != 0.0) {
        for (double& x : in.rate) x -= we;
      }
      r = InMemoryRun(o, in, path, notes);
      output_unit = in.output_unit;
      integrated_unit = in.integrated_unit;
      tau0_s = in.tau0_s;
      gyro = in.is_gyro();
    }
    const d::DriftStatistics& s = r.whole;
    const double u = output_unit.si;
    unit_name = std::string(output_unit.name);
    run_means.push_back(s.mean / u);
    const bool first = figures.empty();
    const std::string suffix = o.series.inputs.size() > 1 && !first
                                   ? "_run" + std::to_string(run_means.size())
                                   : (o.series.inputs.size() > 1 ? "_run1" : "");
    const std::string iu = std::string(integrated_unit.name);
    const double ius = integrated_unit.si;
    figures.push_back(F("mean" + suffix, s.mean / u, unit_name, "mean drift rate"));
    // Standard uncertainty of the mean by 20 batch means: honest for correlated drift.
    if (!r.batch_means.empty()) {
      const d::DriftStatistics m = d::DescribeDrift(r.batch_means, 1.0);
      figures.back().uncertainty =
          m.sigma / std::sqrt(static_cast<double>(r.batch_means.size())) / u;
    }
    figures.push_back(F("sigma" + suffix, s.sigma / u, unit_name, "standard deviation (eq 63)"));
    figures.push_back(F("maximum_spread" + suffix, s.spread / u, unit_name, "max − min"));
    figures.push_back(F("integrated_drift" + suffix, s.integrated_drift / ius, iu,
                        "final minus initial position over the run"));
    figures.push_back(F("integrated_drift_rate" + suffix, s.integrated_drift_rate / u, unit_name,
                        "integrated drift / run length"));
    for (std::size_t k = 0; k < r.intervals.size(); ++k) {
      const d::DriftStatistics& w = r.intervals[k];
      const std::string tag = IntervalTag(o.intervals[k]);
      const std::string span =
          fmt::format("{:g} s to {:g} s", o.intervals[k].first, o.intervals[k].second);
      figures.push_back(F("integrated_drift_" + tag + suffix, w.integrated_drift / ius, iu,
                          "integrated drift from " + span));
      figures.push_back(F("integrated_drift_rate_" + tag + suffix, w.integrated_drift_rate / u,
                          unit_name, "mean drift rate from " + span));
    }
    if (gyro) {
      figures.push_back(F("mean_meru" + suffix, s.mean / units::meru.si(), "meru",
                          "mean drift in milli-earth-rate units"));
      figures.push_back(F("sigma_meru" + suffix, s.sigma / units::meru.si(), "meru", ""));
    }
    const char* bands[] = {"0p674", "1", "2", "3"};
    for (std::size_t k = 0; k < 4; ++k) {
      figures.push_back(F(fmt::format("fraction_within_{}_sigma{}", bands[k], suffix),
                          s.fraction_within[k], "1",
                          fmt::format("Gaussian expectation {:.4f}", d::kGaussianFractions[k])));
    }
    // Short- and long-term drift: the same figures over 1 h and 8 h windows.
    nlohmann::json windows = nlohmann::json::object();
    for (const auto& [name, stats] : r.windows) {
      nlohmann::json list = nlohmann::json::array();
      double worst = 0.0;
      for (const auto& w : stats) {
        // The integrated drift over each interval too (handbook p. 29).
        list.push_back({{"mean", w.mean / u},
                        {"sigma", w.sigma / u},
                        {"spread", w.spread / u},
                        {"integrated_drift", w.integrated_drift / ius},
                        {"integrated_drift_rate", w.integrated_drift_rate / u}});
        worst = std::max(worst, w.sigma / u);
      }
      const double window = name == "short_term" ? o.short_term_s : o.long_term_s;
      figures.push_back(F(name + "_sigma_max" + suffix, worst, unit_name,
                          fmt::format("largest σ of the {:.0f} s windows", window)));
      windows[name] = list;
    }
    // Autocorrelation time (eq 65) and the averaging time to bias the gyro (p. 31).
    try {
      const auto tc = d::FitAutocorrelationTime(r.psi, tau0_s, r.samples);
      Figure f = F("autocorrelation_time" + suffix, tc.time_s, "s",
                   "exponential fit of the autocorrelation (eq 65)");
      f.uncertainty = tc.uncertainty_s;
      figures.push_back(f);
      for (const double p : o.biasing_fractions) {
        figures.push_back(
            F(fmt::format("biasing_time_{}{}", BiasingName(p), suffix),
              d::HandbookBiasingTime(tc.time_s, p), "s",
              fmt::format("averaging time removing {:g} % of random drift (p. 31)", 100 * p)));
      }
    } catch (const ReductionError& e) {
      notes.push_back(path + ": autocorrelation time not resolved: " + e.what());
    }
    nlohmann::json run = {{"input", path},
                          {"samples", s.samples},
                          {"duration_s", s.duration_s},
                          {"windows", windows}};
    if (streamed) run["streamed"] = true;
    if (o.signature.cycle_s > 0) {
      const io::AnalysisInput& in = *loaded;
      // Fault signatures of fig 22-28, in the output unit.
      d::SignatureOptions so = o.signature;
      std::vector<double> rate_out(in.rate.size());
      for (std::size_t i = 0; i < rate_out.size(); ++i) rate_out[i] = in.rate[i] / u;
      const d::SignatureResult sig = d::DiagnoseDriftSignature(rate_out, in.tau0_s, so);
      Figure a2 = F("second_harmonic" + suffix, sig.second_harmonic, unit_name,
                    "second-harmonic amplitude over the cycle (anisoelasticity)");
      a2.uncertainty = sig.second_harmonic_se;
      figures.push_back(a2);
      nlohmann::json findings = nlohmann::json::array();
      for (const auto& f : sig.findings) {
        findings.push_back({{"fault", f.fault},
                            {"evidence", f.evidence},
                            {"time_s", f.time_s},
                            {"magnitude", f.magnitude},
                            {"significance", f.significance}});
        notes.push_back(fmt::format("{}: {} at {:.0f} s: {}", path, f.fault, f.time_s, f.evidence));
      }
      if (sig.findings.empty()) {
        notes.push_back(path + ": the drift follows the normal curve: no fault signature");
      }
      run["signature"] = {
          {"noise_sigma", sig.noise_sigma}, {"unit", unit_name}, {"findings", findings}};
    }
    runs.push_back(run);
    if (progress) std::cerr << std::string(60, ' ') << '\r' << std::flush;
  }
  if (run_means.size() > 1) {
    const d::DayToDay dd = d::DescribeDayToDay(run_means);
    figures.push_back(F("day_to_day_sigma", dd.sigma_of_means, unit_name,
                        "σ of the run means (runs separated by cold restarts)"));
    figures.push_back(F("day_to_day_max_change", dd.max_successive_change, unit_name,
                        "largest change of the mean between successive runs"));
    figures.push_back(F("day_to_day_spread", dd.total_spread, unit_name, "max − min of means"));
  }
  if (!o.rss.empty()) {
    figures.push_back(F("rss", d::RootSumSquare(o.rss), unit_name, "eq 64 of the --rss values"));
  }
  nlohmann::json doc = io::ResultDocument("drift", figures);
  doc["runs"] = runs;
  doc["notes"] = notes;
  return Emit(o.out, o.json, doc, io::FiguresTable(figures) + NoteLines(notes));
}

}  // namespace

Action AddDriftCommand(CLI::App& app) {
  auto o = std::make_shared<DriftCli>();
  auto* cmd = app.add_subcommand(
      "drift",
      "The handbook's drift description of drift runs (eq 63-65): mean, σ, σ bands, "
      "spread, integrated drift, short/long-term, day-to-day, autocorrelation time");
  AddSeriesOptions(cmd, o->series, /*several_inputs=*/true);
  cmd->add_option("--latitude", o->latitude_deg, "site latitude for earth-rate removal, deg");
  cmd->add_option("--ia,--orientation", o->ia,
                  "direction of the input axis for earth-rate removal (N, E, S, "
                  "W, Up, Down)");
  cmd->add_option("--ia-azimuth", o->ia_azimuth_deg,
                  "input-axis azimuth for earth-rate removal, deg clockwise from north (instead "
                  "of --ia)");
  cmd->add_option("--ia-elevation", o->ia_elevation_deg,
                  "input-axis elevation above the horizontal, deg (with --ia-azimuth; default 0)");
  cmd->add_option("--interval", o->interval_text,
                  "integrated drift and mean rate over START:END, s from the record start "
                  "(several, or comma-separated)")
      ->delimiter(',');
  cmd->add_option("--max-lag", o->max_lag_s,
                  "largest autocorrelation lag, s (default min(n/4, 1e5) samples; at most n/2)");
  cmd->add_option("--short-term", o->short_term_s, "short-term window, s (handbook: 1 h)");
  cmd->add_option("--long-term", o->long_term_s, "long-term window, s (handbook: 8 h)");
  cmd->add_option("--biasing-fraction", o->biasing_fractions,
                  "fractions of random drift to remove by averaging (p. 31), comma-separated "
                  "(default 0.683,0.954)")
      ->delimiter(',')
      ->check(CLI::Range(1e-6, 1 - 1e-6));
  cmd->add_option("--rss", o->rss, "σ of independent error sources to combine (eq 64)")
      ->delimiter(',');
  o->signature.cycle_s = 0.0;
  cmd->add_option("--signature-cycle", o->signature.cycle_s,
                  "diagnose fault signatures (fig 22-28) over cycles of this period, s")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--slew-period", o->signature.slew_period_s,
                  "period of the slewing signals, s (flotation-temperature check)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--signature-window", o->signature.window_s,
                  "local window of the diagnosis, s (default 60)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--anisoelastic-limit", o->signature.anisoelastic_limit,
                  "second-harmonic amplitude that counts as a fault, output unit")
      ->check(CLI::NonNegativeNumber);
  AddStreamOptions(cmd, o->stream);
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() {
    if (!o->ia.empty() && !std::isnan(o->ia_azimuth_deg)) {
      throw InputError("--ia and --ia-azimuth both give the input axis: use one");
    }
    if (!std::isnan(o->ia_elevation_deg) && std::isnan(o->ia_azimuth_deg)) {
      throw InputError("--ia-elevation needs --ia-azimuth DEG (the axis's azimuth)");
    }
    if (!std::isnan(o->ia_azimuth_deg) && !std::isfinite(o->ia_azimuth_deg)) {
      throw InputError("--ia-azimuth must be a finite angle, deg clockwise from north");
    }
    if (!std::isnan(o->ia_elevation_deg) && !(std::fabs(o->ia_elevation_deg) <= 90)) {
      throw InputError("--ia-elevation must be within [-90, 90] degrees above the horizontal");
    }
    if (!std::isnan(o->max_lag_s) && !(o->max_lag_s > 0 && std::isfinite(o->max_lag_s))) {
      throw InputError("--max-lag must be a positive number of seconds");
    }
    o->intervals.clear();
    for (const auto& text : o->interval_text) o->intervals.push_back(ParseInterval(text));
    for (std::size_t i = 0; i < o->biasing_fractions.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (BiasingName(o->biasing_fractions[i]) == BiasingName(o->biasing_fractions[j])) {
          throw InputError(fmt::format(
              "--biasing-fraction {:g},{:g}: both name the figure biasing_time_{}; give "
              "fractions that differ in their whole percent",
              o->biasing_fractions[j], o->biasing_fractions[i],
              BiasingName(o->biasing_fractions[i])));
        }
      }
    }
    if (o->signature.cycle_s == 0.0 &&
        (o->signature.slew_period_s > 0 || o->signature.anisoelastic_limit > 0)) {
      throw InputError("--slew-period and --anisoelastic-limit need --signature-cycle S");
    }
    if (o->signature.cycle_s > 0) {
      try {
        o->signature.Validate();
      } catch (const ParameterError& e) {
        throw InputError(std::string("drift signature options: ") + e.what());
      }
    }
    return RunDrift(*o);
  };
}

}  // namespace gyrolab::cli
