#include "gyrolab/reduction/gyro/rate_test_notes.h"

#include <fmt/format.h>

#include "gyrolab/core/units.h"

namespace gyrolab::reduction {

void AddRateTestNotes(double scale_factor, const earth::Site& site,
                      std::vector<std::string>& quality_flags) {
  if (scale_factor < 0.0) {
    quality_flags.push_back(
        "K is negative: the capture current seems to have the opposite sign convention "
        "(positive current must measure positive rate about +IA)");
  }
  if (site.azimuth_rad != 0.0) {
    quality_flags.push_back(fmt::format(
        "site azimuth {:.4f} deg is not applied: the orientations are taken as true NED",
        (site.azimuth_rad * units::rad).in(units::deg)));
  }
}

}  // namespace gyrolab::reduction
