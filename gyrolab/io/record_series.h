#pragma once
// One channel of a gyrolab test record (records/csv.h, docs/reference/record-csv.md) as a sample
// series for the drift analyses (allan, drift, psd with `--format record`), so that a simulated or
// lab record is analysed without re-exporting it:
//   - a current channel (the readout "torquer_current", amperes, or a truth channel ending in
//     "_A") is converted by a scale factor given in the declared unit per mA — a captured
//     gyro's torquer scale factor K in deg/h/mA turns capture current into rate:
//     sample = I[mA] · scale_factor_per_mA · scale, in the declared unit;
//   - any other channel (the truth channels: what a simulation injected) is SI by the record
//     format: sample = value · scale, and Series::si_values is set so that the declared unit
//     must be the SI unit of the data kind (rad/s, rad, m/s2, m/s, s);
//   - `segment` > 0 keeps only that segment (1-based, recording order: in a six-position-rate
//     record segment N is position N);
//   - the time column is the record's time_s (empty when the record has none).
#include <string>
#include <string_view>

#include "gyrolab/io/series_file.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::io {

// True for channels holding a current in amperes: the readout "torquer_current" and channels
// whose name ends in "_A" but not "_per_A".
bool IsCurrentChannel(std::string_view quantity);

// The series of channel `options.column` of `record` (see above). `source` (the path) starts
// every message. Throws InputError: no channel named (listing the record's channels), a
// current channel without a scale factor, a scale factor on a non-current channel, a scale
// factor that is zero or not finite, a segment the record does not have (listing them).
Series RecordChannelSeries(const records::TestRecord& record, const std::string& source,
                           const SeriesReadOptions& options);

// LoadRecordCsv(path) (the latitude line is optional: the analyses do not need the site),
// then RecordChannelSeries.
Series ReadRecordSeries(const std::string& path, const SeriesReadOptions& options);

}  // namespace gyrolab::io
