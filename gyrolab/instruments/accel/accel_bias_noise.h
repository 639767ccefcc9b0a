#pragma once
// The bias noise of an accelerometer as diagram blocks, shared by rungs 1 and 3: white
// acceleration noise of density N (velocity random walk, m/s²/√Hz = m/s/√s) plus a first-order
// Gauss-Markov bias (bias instability σ, correlation time τ), each sampled and held every
// noise_period_s, summed into one signal (m/s², the injected truth).
#include <string>

#include "gyrolab/instruments/accel/accel_parameters.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

// Adds the noise blocks to `b` and returns the name of the block whose output "y" is the bias
// noise (m/s²): "bias_noise", a Summer of the enabled terms or a zero Constant when both are
// off. The white term is block "velocity_random_walk", the Gauss-Markov term "bias_instability".
std::string AddAccelBiasNoise(sim::DiagramBuilder& b, const PendulousAccelParameters& p);

}  // namespace gyrolab::instruments
