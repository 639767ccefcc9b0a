// TestRecord (declared in test_record.h): channel look-up and consistency checks.
#include "gyrolab/records/test_record.h"

#include <cmath>
#include <set>
#include <string>

#include <Eigen/Geometry>  // cross()

#include "gyrolab/core/error.h"

namespace gyrolab::records {
namespace {

// Tolerance on |ia| = |oa| = 1 and ia · oa = 0: orientations are built from exact axis codes or
// rotation matrices, whose rounding stays many orders of magnitude below this.
constexpr double kOrientationTolerance = 1e-9;

// "record 'six_position_currents.csv'" or "record" for the start of a message.
std::string Where(const TestRecord& record) {
  return record.source.empty() ? std::string("record") : "record '" + record.source + "'";
}

// Throws InputError unless every channel in `channels` has `count` values and a unique name.
void CheckChannels(const TestRecord& record, const std::vector<Channel>& channels, const char* kind,
                   std::size_t count) {
  std::set<std::string> names;
  for (const Channel& channel : channels) {
    // A channel must be named so reductions can find it.
    if (channel.quantity.empty()) {
      throw InputError(Where(record) + ": a " + kind +
                       " channel has no quantity name; name every channel");
    }
    // Names are keys: two channels with one name would make look-ups ambiguous.
    if (!names.insert(channel.quantity).second) {
      throw InputError(Where(record) + ": two " + kind + " channels are named '" +
                       channel.quantity + "'; give each channel a unique name");
    }
    // Every channel is sampled at the record's sample times.
    if (channel.values.size() != count) {
      throw InputError(Where(record) + ": " + kind + " channel '" + channel.quantity + "' has " +
                       std::to_string(channel.values.size()) + " values but the record has " +
                       std::to_string(count) + " samples; give every channel one value per sample");
    }
  }
}

}  // namespace

// Spin reference axis sa = ia × oa (IEEE Std 528 right-handed IA, OA, SRA triad).
Eigen::Vector3d GyroOrientation::sa_n() const { return ia_n.cross(oa_n); }

std::size_t TestRecord::sample_count() const {
  if (!time_s.empty() || readouts.empty()) return time_s.size();
  return readouts.front().values.size();
}

const Channel& TestRecord::Readout(const std::string& quantity) const {
  for (const Channel& channel : readouts) {
    if (channel.quantity == quantity) return channel;
  }
  // Name the channel asked for and the ones there are, so the fix is obvious.
  std::string available;
  for (const Channel& channel : readouts) {
    available += (available.empty() ? "'" : ", '") + channel.quantity + "'";
  }
  if (available.empty()) available = "none";
  throw InputError(Where(*this) + ": no readout channel '" + quantity +
                   "' (readout channels: " + available +
                   "); record that channel or select one of those in the reduction options");
}

void TestRecord::Validate() const {
  // The site must be a place on the earth (latitude within ±90°, plausible height and g).
  try {
    site.Validate();
  } catch (const ParameterError& error) {
    throw InputError(Where(*this) + ": " + error.what());
  }

  // Sample times, when recorded, are finite.
  const std::size_t count = sample_count();
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i])) {
      throw InputError(Where(*this) + ": time_s[" + std::to_string(i) +
                       "] is not finite; every sample time must be a number of seconds");
    }
  }

  // Every readout and truth channel has one value per sample.
  CheckChannels(*this, readouts, "readout", count);
  CheckChannels(*this, truth, "truth", count);

  // Segments lie inside the samples, in recording order, without overlapping.
  std::size_t previous_end = 0;
  for (const Segment& segment : segments) {
    const std::string name = Where(*this) + ": segment '" + segment.label + "'";
    if (segment.begin > segment.end || segment.end > count) {
      throw InputError(name + " covers samples [" + std::to_string(segment.begin) + ", " +
                       std::to_string(segment.end) + ") outside the record's " +
                       std::to_string(count) +
                       " samples; segments must satisfy begin <= end <= " + std::to_string(count));
    }
    if (segment.begin < previous_end) {
      throw InputError(name + " begins at sample " + std::to_string(segment.begin) +
                       " before the previous segment ends (" + std::to_string(previous_end) +
                       "); list segments in recording order without overlap");
    }
    previous_end = segment.end;

    // The commanded orientation is a right-handed orthonormal IA, OA pair.
    const GyroOrientation& o = segment.orientation;
    if (!o.ia_n.allFinite() || !o.oa_n.allFinite() ||
        std::fabs(o.ia_n.norm() - 1.0) > kOrientationTolerance ||
        std::fabs(o.oa_n.norm() - 1.0) > kOrientationTolerance ||
        std::fabs(o.ia_n.dot(o.oa_n)) > kOrientationTolerance) {
      throw InputError(name +
                       " orientation is not a pair of perpendicular unit vectors (ia_n, oa_n); "
                       "give the input and output axes as perpendicular unit vectors in NED");
    }
  }
}

}  // namespace gyrolab::records
