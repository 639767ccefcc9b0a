#pragma once
// The dividing head of the accelerometer jobs (accel_tilt_job, accel_linearity_job): its
// [dividing_head] scenario keys and how the case is mounted on it. The head axis is
// horizontal east-west; at dial 0 IA points north (or lies along the axis for the hinge
// test). Case mounting R_tc in table axes (x = zero mark N, y = Up, z = the axis, E), case
// axes (IA, PA, HA = IA × PA):
//   kHa, tilt about HA: IA = x, PA = y, HA = z     (PA up at dial 0): f_c = g (sin α, cos α, 0)
//   kPa, tilt about PA: IA = x, PA = −z, HA = y    (HA up at dial 0): f_c = g (sin α, 0, cos α)
//   kIa, hinge test:    IA = z, PA = x, HA = y     (HA up at dial 0)
// kPa is the convention of `gyrolab reduce accel-linearity --tilt-axis pendulous`.
#include "gyrolab/earth/site.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::scenario {

enum class AccelHeadAxis { kHa, kPa, kIa };

// `errors` (dial errors) at `site` with the mounting of `axis`; `ideal` drops the dial errors
// (the truth run).
lab::DividingHeadParameters AccelDividingHead(const earth::Site& site,
                                              const lab::DividingHeadParameters& errors,
                                              AccelHeadAxis axis, bool ideal);

// [dividing_head]: dial_error_offset_arcsec, dial_eccentricity_arcsec,
// dial_eccentricity_phase_deg (into `errors`), tilt_axis = "HA" | "PA" (into
// `tilt_about_pa`). Throws ConfigError at the key; absent table: unchanged.
void ReadAccelDividingHead(TomlTableReader head, lab::DividingHeadParameters& errors,
                           bool& tilt_about_pa);

}  // namespace gyrolab::scenario
