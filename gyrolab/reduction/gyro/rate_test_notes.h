#pragma once
// Plausibility notes shared by the rate-test reductions (six-position closed form and the
// multi-position least squares): a negative torquer scale factor (the current's sign
// convention is reversed) and a stand azimuth that the reduction does not apply.
#include <string>
#include <vector>

#include "gyrolab/earth/site.h"

namespace gyrolab::reduction {

void AddRateTestNotes(double scale_factor, const earth::Site& site,
                      std::vector<std::string>& quality_flags);

}  // namespace gyrolab::reduction
