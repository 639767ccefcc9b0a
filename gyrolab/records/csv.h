#pragma once
// The record CSV format: a lab's (or a simulation's) test record as one comma-separated text
// file. Reference with an example: docs/reference/record-csv.md.
//
//   # gyrolab_record = 1                 optional metadata lines "# key = value", before the
//   # procedure = six-position-rate      header: gyrolab_record (format version, 1),
//   # latitude_deg = 40.88               procedure, latitude_deg (required), longitude_deg,
//   # gravity_mps2 = 9.80222             height_m, gravity_mps2 (0 or absent: WGS84 normal g)
//   time_s,position,current_mA,temperature_degC      header row: column names
//   0,1,-0.4153,71.1                     one row per sample
//
// Columns (names are case-sensitive, any order):
//   current_mA  torquer (capture) current in mA → readout channel "torquer_current" in
//               amperes, positive when it measures a positive rate about IA. Required unless
//               the file has readout_ columns.
//   readout_<quantity>_<unit>  any other readout (table rate, encoder angle, pickoff
//               voltage), with <unit> as for truth columns below (also deg_per_s, V, mps):
//               e.g. readout_table_rate_deg_per_s → channel "table_rate_rad_per_s" in rad/s.
//   position    handbook position number. Required unless `ia` and `oa` are given; without
//               them it must be 1-6 and selects the handbook orientation (six_position.h).
//   ia, oa      optional pair of direction codes (N, E, S, W, Up, Down, North…, any case) of the
//               input and output axes: any orientation, for multi-position tests. With them,
//               `position` may be any integer >= 0 (0 = unnumbered), or 1-6 when the procedure
//               is six-position-rate.
//   time_s      optional sample time, seconds from the start of the test.
//   truth_<quantity>_<unit>  truth channels (what a simulation injected). <unit> is `si` (the
//               value is SI and the channel is named <quantity>), an SI unit token kept in the
//               channel name (rad_per_s, rad_per_s_per_A, rad_per_s_per_mps2, rad, A, s, m,
//               mps2, mps, V), or an engineering unit converted to SI on reading (deg_per_h,
//               deg_per_s → rad_per_s, deg_per_h_per_mA → rad_per_s_per_A, mA → A, deg → rad).
//   anything else (temperature, notes) is allowed and ignored.
// Cells are trimmed of blanks; blank lines are skipped; '#' lines after the header are
// comments. Consecutive rows with the same (position, ia, oa) form one Segment; a position
// (key) that appears again after another one is an error.
//
// Errors: every problem throws InputError with one message "FILE:LINE: what is wrong; how to
// fix it" (missing column, non-numeric or non-finite cell, position outside 1-6, wrong cell
// count, empty file, duplicate column, bad metadata, repeated position, ...).
//
// Numbers: parsed with fast_float from one in-memory buffer (hundreds of MB/s); written as the
// shortest decimal that reads back to the same double (std::to_chars). current_mA (and truth
// mA) cells are scaled by moving the decimal point, not by multiplying, so a record written
// and read back has bit-identical currents, times and SI truth values. Site angles are written
// in degrees and read back to within 1 ulp.
#include <iosfwd>
#include <string>
#include <string_view>

#include "gyrolab/records/test_record.h"

namespace gyrolab::records {

// Readout channel that holds the current_mA column, in amperes.
inline constexpr std::string_view kTorquerCurrentChannel = "torquer_current";

// Reads a record CSV from `text`; `source_name` (usually the path) starts every error message.
// The record's source is set to `source_name`. Throws InputError. The metadata line
// latitude_deg is required unless `latitude_from_caller` (the caller sets record.site, e.g.
// from `--latitude`); a latitude_deg line present is then still read and validated.
TestRecord ParseRecordCsv(std::string_view text, const std::string& source_name,
                          bool latitude_from_caller = false);

// Reads all of `in`, then as ParseRecordCsv. Throws InputError.
TestRecord ReadRecordCsv(std::istream& in, const std::string& source_name,
                         bool latitude_from_caller = false);

// Reads the file at `path` (errors name it). Throws InputError, also when it cannot be opened.
TestRecord LoadRecordCsv(const std::string& path, bool latitude_from_caller = false);

// Writes `record` in the record CSV format: metadata, then columns time_s (when the record has
// times), position (when any segment has a number), ia, oa, current_mA (from readout channel
// "torquer_current", amperes) and truth_<quantity>_<unit> for every truth channel (unit token
// kept when the quantity ends with an SI token, `si` appended otherwise).
// Throws InputError when the record does not validate, and ParameterError when it cannot be
// written in this format (other readout channels, samples outside segments, empty segments,
// axes not along N/E/S/W/Up/Down, a segment key repeated).
void WriteRecordCsv(const TestRecord& record, std::ostream& out);

}  // namespace gyrolab::records
