#include "series_options.h"

#include <fmt/format.h>

#include "gyrolab/core/error.h"

namespace gyrolab::cli {

void AddSeriesOptions(CLI::App* cmd, SeriesCli& o, bool several_inputs) {
  auto* input = cmd->add_option("--input", o.inputs,
                                several_inputs ? "data file(s); several files are runs separated "
                                                 "by cold restarts"
                                               : "data file");
  input->required();
  if (!several_inputs) input->expected(1);
  cmd->add_option("--format", o.format,
                  "text (default), f64, f32, i32 (raw little-endian), hdf5 or record (a "
                  "gyrolab record CSV: --channel, --scale-factor, --record-segment)");
  cmd->add_option("--column", o.column, "text: column name or 1-based index; hdf5: dataset path");
  cmd->add_option("--time-column", o.time_column,
                  "text: time column in seconds (default: a "
                  "column named time_s, time or t)");
  cmd->add_option("--scale", o.scale, "multiply every sample by this (e.g. a pulse weight)");
  cmd->add_option("--channel", o.channel,
                  "record: readout channel (torquer_current) or truth channel "
                  "(true_input_rate, …) to analyse");
  cmd->add_option("--scale-factor", o.scale_factor,
                  "record: converts a current channel, in --units per mA (e.g. the torquer "
                  "scale factor K in deg/h/mA)");
  cmd->add_option("--record-segment", o.record_segment,
                  "record: analyse segment N only (1-based, in recording order; "
                  "six-position: N = position)")
      ->check(CLI::Range(std::size_t{1}, std::numeric_limits<std::size_t>::max()));
  cmd->add_option("--data", o.data,
                  "rate, angle, increment, specific-force, "
                  "velocity-increment, phase or frequency")
      ->required();
  cmd->add_option("--units", o.units,
                  "unit of the samples: deg/h, deg/s, rad/s, rad, arcsec, "
                  "m/s2, ug, m/s, s, 1 …")
      ->required();
  cmd->add_option("--output-units", o.output_units,
                  "unit of the reported rates (default: the "
                  "input unit; deg/h for angles)");
  cmd->add_option("--rate-hz", o.rate_hz, "sample rate, Hz (default: from the time column)");
  cmd->add_option("--gaps", o.gaps,
                  "refuse (default): stop at time gaps or disorder; ignore: "
                  "analyse as equally spaced and note it")
      ->check(CLI::IsMember({"refuse", "ignore"}));
}

LoadedInput LoadAnalysisInput(const SeriesCli& o, const std::string& path) {
  io::SeriesReadOptions read;
  read.format = io::ParseSeriesFormat(o.format);
  const bool record = read.format == io::SeriesFormat::kRecord;
  if (!record && (!o.channel.empty() || !std::isnan(o.scale_factor) || o.record_segment > 0)) {
    throw InputError(
        "--channel, --scale-factor and --record-segment read a gyrolab record CSV: add "
        "--format record");
  }
  if (record && (!o.column.empty() || !o.time_column.empty())) {
    throw InputError(
        "--format record: choose the channel with --channel (times come from the record's "
        "time_s), not --column or --time-column");
  }
  read.column = record ? o.channel : o.column;
  read.time_column = o.time_column;
  read.scale = o.scale;
  read.scale_factor_per_mA = o.scale_factor;
  read.segment = o.record_segment;
  if (!std::isfinite(o.scale) || o.scale == 0.0) {
    throw InputError("--scale must be a finite, non-zero number");
  }
  const io::DataKind kind = io::ParseDataKind(o.data);
  const io::Series series = io::ReadSeries(path, read);
  LoadedInput loaded;
  double rate_hz = o.rate_hz;
  if (!series.time_s.empty()) {
    const io::TimingReport timing = io::CheckTiming(series.time_s);
    if (!timing.clean()) {
      const std::string what = path + ": " + timing.Describe(series.time_s);
      if (o.gaps == "refuse") {
        throw InputError(what +
                         (record ? "; select one segment with --record-segment N, or"
                                 : "; repair the record, cut it at the gap, or") +
                         " pass --gaps ignore");
      }
      loaded.notes.push_back(what + " (analysed as equally spaced: --gaps ignore)");
    }
    if (rate_hz == 0.0 && timing.nominal_period_s > 0) rate_hz = 1.0 / timing.nominal_period_s;
  }
  if (rate_hz == 0.0) {
    throw InputError(path + ": no time column, so give the sample rate with --rate-hz");
  }
  loaded.input = io::PrepareAnalysisInput(series, kind, o.units, rate_hz, o.output_units);
  return loaded;
}

}  // namespace gyrolab::cli
