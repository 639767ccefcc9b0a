#include "gyrolab/instruments/accel/accel_bias_noise.h"

#include <memory>
#include <vector>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/noise/noise_blocks.h"

namespace gyrolab::instruments {

std::string AddAccelBiasNoise(sim::DiagramBuilder& b, const PendulousAccelParameters& p) {
  const TimeNs period = SecondsToNs(p.noise_period_s);
  std::vector<std::string> noises;
  if (p.velocity_random_walk > 0) {
    b.Add(std::make_shared<blocks::WhiteNoise>("velocity_random_walk", p.velocity_random_walk,
                                               period));
    noises.push_back("velocity_random_walk");
  }
  if (p.markov_sigma > 0) {
    b.Add(std::make_shared<blocks::GaussMarkov>("bias_instability", p.markov_sigma,
                                                p.markov_correlation_time, period));
    noises.push_back("bias_instability");
  }
  if (noises.empty()) {
    b.Add(std::make_shared<blocks::Constant>("bias_noise", Eigen::VectorXd::Zero(1)));
    return "bias_noise";
  }
  b.Add(std::make_shared<blocks::Summer>("bias_noise", std::vector<double>(noises.size(), 1.0)));
  for (std::size_t i = 0; i < noises.size(); ++i) {
    b.Connect(noises[i], "y", "bias_noise", "in" + std::to_string(i));
  }
  return "bias_noise";
}

}  // namespace gyrolab::instruments
