#include "gyrolab/instruments/gyro/random_drift.h"

#include <memory>
#include <vector>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/noise/noise_blocks.h"

namespace gyrolab::instruments {

std::string AddRandomDrift(sim::DiagramBuilder& b, const FloatedGyroParameters& p) {
  const TimeNs noise_period = SecondsToNs(p.noise_period_s);
  std::vector<std::string> noises;
  if (p.angle_random_walk > 0) {
    b.Add(std::make_shared<blocks::WhiteNoise>("angle_random_walk", p.angle_random_walk,
                                               noise_period));
    noises.push_back("angle_random_walk");
  }
  if (p.markov_sigma > 0) {
    b.Add(std::make_shared<blocks::GaussMarkov>("markov_drift", p.markov_sigma,
                                                p.markov_correlation_time, noise_period));
    noises.push_back("markov_drift");
  }
  if (noises.empty()) {
    b.Add(std::make_shared<blocks::Constant>("random_drift", Eigen::VectorXd::Zero(1)));
    return "random_drift";
  }
  b.Add(std::make_shared<blocks::Summer>("random_drift", std::vector<double>(noises.size(), 1.0)));
  for (std::size_t i = 0; i < noises.size(); ++i) {
    b.Connect(noises[i], "y", "random_drift", "in" + std::to_string(i));
  }
  return "random_drift";
}

}  // namespace gyrolab::instruments
