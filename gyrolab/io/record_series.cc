#include "gyrolab/io/record_series.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/csv.h"

namespace gyrolab::io {
namespace {

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// "readout channels: torquer_current (A, column current_mA); truth channels: a, b (SI)".
std::string ChannelList(const records::TestRecord& record) {
  std::vector<std::string> readouts, truth;
  for (const auto& c : record.readouts) {
    readouts.push_back(c.quantity == records::kTorquerCurrentChannel
                           ? c.quantity + " (A, column current_mA)"
                           : c.quantity);
  }
  for (const auto& c : record.truth) truth.push_back(c.quantity);
  std::string list = fmt::format("readout channels: {}", fmt::join(readouts, ", "));
  if (!truth.empty()) list += fmt::format("; truth channels (SI): {}", fmt::join(truth, ", "));
  return list;
}

const records::Channel* FindChannel(const records::TestRecord& record, const std::string& name) {
  for (const auto& c : record.readouts) {
    if (c.quantity == name) return &c;
  }
  for (const auto& c : record.truth) {
    if (c.quantity == name) return &c;
  }
  return nullptr;
}

}  // namespace

bool IsCurrentChannel(std::string_view quantity) {
  return quantity == records::kTorquerCurrentChannel ||
         (EndsWith(quantity, "_A") && !EndsWith(quantity, "_per_A"));
}

Series RecordChannelSeries(const records::TestRecord& record, const std::string& source,
                           const SeriesReadOptions& options) {
  if (options.column.empty()) {
    throw InputError(
        fmt::format("{}: --format record needs --channel NAME; {}", source, ChannelList(record)));
  }
  const records::Channel* channel = FindChannel(record, options.column);
  if (channel == nullptr) {
    throw InputError(fmt::format("{}: the record has no channel '{}'; {}", source, options.column,
                                 ChannelList(record)));
  }
  const bool current = IsCurrentChannel(channel->quantity);
  const bool have_factor = !std::isnan(options.scale_factor_per_mA);
  if (have_factor &&
      (!std::isfinite(options.scale_factor_per_mA) || options.scale_factor_per_mA == 0.0)) {
    throw InputError("--scale-factor must be a finite, non-zero number (the declared unit per mA)");
  }
  if (current && !have_factor) {
    throw InputError(fmt::format(
        "{}: channel '{}' is a current (A); give --scale-factor in the declared --units per mA "
        "(e.g. the torquer scale factor K in deg/h/mA with --units deg/h) to convert it",
        source, channel->quantity));
  }
  if (!current && have_factor) {
    throw InputError(fmt::format(
        "{}: --scale-factor converts a current channel, and '{}' holds SI values already; "
        "drop it (--scale multiplies any channel)",
        source, channel->quantity));
  }
  std::size_t begin = 0, end = channel->values.size();
  if (options.segment > 0) {
    if (options.segment > record.segments.size()) {
      std::vector<std::string> labels;
      for (std::size_t k = 0; k < record.segments.size(); ++k) {
        labels.push_back(fmt::format("{} = {}", k + 1, record.segments[k].label));
      }
      throw InputError(fmt::format("{}: --record-segment {}: the record has {} segment(s){}{}",
                                   source, options.segment, record.segments.size(),
                                   labels.empty() ? "" : ": ", fmt::join(labels, "; ")));
    }
    const records::Segment& segment = record.segments[options.segment - 1];
    begin = segment.begin;
    end = segment.end;
  }
  Series s;
  s.source = source;
  s.column = channel->quantity;
  s.si_values = !current;
  s.values.reserve(end - begin);
  const double factor = current ? options.scale_factor_per_mA * options.scale : options.scale;
  for (std::size_t k = begin; k < end; ++k) {
    const double value =
        current ? (channel->values[k] * units::A).in(units::mA) : channel->values[k];
    if (!std::isfinite(value * factor)) {
      throw InputError(fmt::format(
          "{}: channel '{}' sample {} = {} × the scale {} is not finite; check --scale{}", source,
          channel->quantity, k - begin, value, factor, current ? " and --scale-factor" : ""));
    }
    s.values.push_back(value * factor);
  }
  if (!record.time_s.empty()) {
    s.time_s.assign(record.time_s.begin() + static_cast<std::ptrdiff_t>(begin),
                    record.time_s.begin() + static_cast<std::ptrdiff_t>(end));
  }
  if (s.values.empty()) throw InputError(source + ": no samples in the record");
  return s;
}

Series ReadRecordSeries(const std::string& path, const SeriesReadOptions& options) {
  const records::TestRecord record = records::LoadRecordCsv(path, /*latitude_from_caller=*/true);
  return RecordChannelSeries(record, path, options);
}

}  // namespace gyrolab::io
