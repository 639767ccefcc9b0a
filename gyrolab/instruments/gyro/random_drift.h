#pragma once
// The random drift of a floated gyro as diagram blocks, shared by every rung that simulates
// in a diagram: white rate noise of density N (angle random walk) plus a first-order
// Gauss-Markov drift, each sampled and held every noise_period_s, summed into one signal.
#include <string>

#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

// Adds the noise blocks to `b` and returns the name of the block whose output "y" is the
// random drift (rad/s): a Summer of the enabled terms, or a zero Constant when both are off.
std::string AddRandomDrift(sim::DiagramBuilder& b, const FloatedGyroParameters& p);

}  // namespace gyrolab::instruments
