#include "gyrolab/scenario/accel_dividing_head.h"

#include <cmath>

#include "gyrolab/core/units.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {

namespace u = gyrolab::units;

lab::DividingHeadParameters AccelDividingHead(const earth::Site& site,
                                              const lab::DividingHeadParameters& errors,
                                              AccelHeadAxis axis, bool ideal) {
  lab::DividingHeadParameters head = errors;
  head.site = site;
  head.geometry.axis_n = Eigen::Vector3d(0, 1, 0);
  head.geometry.zero_mark_n = Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  switch (axis) {
    case AccelHeadAxis::kHa:
      head.geometry.case_ia_t = x;
      head.geometry.case_oa_t = y;
      break;
    case AccelHeadAxis::kPa:
      head.geometry.case_ia_t = x;
      head.geometry.case_oa_t = -z;
      break;
    case AccelHeadAxis::kIa:
      head.geometry.case_ia_t = z;
      head.geometry.case_oa_t = x;
      break;
  }
  if (ideal) head.dial_error_offset = head.dial_eccentricity = 0.0;
  return head;
}

void ReadAccelDividingHead(TomlTableReader head, lab::DividingHeadParameters& errors,
                           bool& tilt_about_pa) {
  if (!head.present()) return;
  ReadSi(head, "dial_error_offset_arcsec", u::arcsec, errors.dial_error_offset);
  ReadSi(head, "dial_eccentricity_arcsec", u::arcsec, errors.dial_eccentricity);
  ReadSi(head, "dial_eccentricity_phase_deg", u::deg, errors.dial_eccentricity_phase);
  if (auto axis = head.String("tilt_axis")) {
    if (*axis == "HA") {
      tilt_about_pa = false;
    } else if (*axis == "PA") {
      tilt_about_pa = true;
    } else {
      head.Fail("tilt_axis", "must be \"HA\" or \"PA\" (the case axis along the head axis)");
    }
  }
  // A dividing head reads to arc seconds; a degree of dial error is a wrong unit, not a head.
  if (std::fabs(errors.dial_error_offset) > (1.0 * u::deg).si() ||
      std::fabs(errors.dial_eccentricity) > (1.0 * u::deg).si()) {
    head.Fail("dial_error_offset_arcsec", "dial errors must be below 3600 arcsec");
  }
  head.Finish();
}

}  // namespace gyrolab::scenario
