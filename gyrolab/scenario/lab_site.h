#pragma once
// The default [site] of every scenario: the laboratory of the handbook's worked examples,
// 40.88° N, 74.26° W, 100 m above the ellipsoid, gravity from the WGS84 normal formula.
// One definition, so that a scenario without [site] and the docs' "40.88° N" agree.
#include "gyrolab/earth/site.h"

namespace gyrolab::scenario {

inline earth::Site LabSite() { return earth::Site::AtDegrees(40.88, -74.26, 100.0); }

}  // namespace gyrolab::scenario
