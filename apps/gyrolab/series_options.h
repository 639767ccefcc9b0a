#pragma once
// Command-line options shared by the drift-analysis commands (allan, drift, psd): which file,
// how to read it, what the samples are. The data kind and unit are required: gyrolab never
// guesses whether a column is rate, angle or phase.
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "gyrolab/io/analysis_input.h"

namespace gyrolab::cli {

struct SeriesCli {
  std::vector<std::string> inputs;
  std::string format = "text";
  std::string column, time_column;
  std::string data, units, output_units;
  double scale = 1.0;
  double rate_hz = 0.0;
  std::string gaps = "refuse";
  // --format record: the channel, the scale factor of a current channel (declared unit per
  // mA; NaN when not given) and the one segment to read (1-based; 0 = all).
  std::string channel;
  double scale_factor = std::numeric_limits<double>::quiet_NaN();
  std::size_t record_segment = 0;
};

void AddSeriesOptions(CLI::App* cmd, SeriesCli& o, bool several_inputs);

struct LoadedInput {
  io::AnalysisInput input;
  std::vector<std::string> notes;  // e.g. timing problems accepted under --gaps ignore
};
LoadedInput LoadAnalysisInput(const SeriesCli& o, const std::string& path);

}  // namespace gyrolab::cli
