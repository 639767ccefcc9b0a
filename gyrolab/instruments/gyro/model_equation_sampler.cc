#include "gyrolab/instruments/gyro/model_equation_sampler.h"

#include <cmath>

#include "gyrolab/blocks/noise/gauss_markov.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/random.h"

namespace gyrolab::instruments {

ModelEquationSampler::ModelEquationSampler(const FloatedGyroParameters& parameters,
                                           double sample_period_s, std::uint64_t seed,
                                           const std::string& path)
    : p_(parameters),
      white_(seed, path + "/angle_random_walk"),
      markov_stream_(seed, path + "/markov_drift") {
  p_.Validate();
  Require(sample_period_s > 0 && std::isfinite(sample_period_s),
          "ModelEquationSampler sample period", "must be > 0 s");
  gain_ = p_.AngularMomentum() / p_.torquer_scale_factor;
  white_sigma_ = p_.angle_random_walk / std::sqrt(sample_period_s);
  const blocks::GaussMarkovStep markov =
      blocks::DiscretiseGaussMarkov(p_.markov_sigma, p_.markov_correlation_time, sample_period_s);
  phi_ = markov.phi;
  drive_sigma_ = markov.drive_sigma;
  if (p_.turn_on_bias_sigma > 0) {
    RandomStream turn_on(seed, path + "/turn_on_bias");
    turn_on_bias_ = p_.turn_on_bias_sigma * turn_on.Gaussian();
  }
}

void ModelEquationSampler::Sample(std::span<const double> w_ia, std::span<const double> a_i,
                                  std::span<const double> a_s, std::span<double> current) {
  Require(w_ia.size() == a_i.size() && a_i.size() == a_s.size() && a_s.size() == current.size(),
          "ModelEquationSampler::Sample", "all spans must have the same length");
  const double r = p_.fixed_drift + turn_on_bias_, ui = p_.mass_unbalance_ia,
               us = -p_.mass_unbalance_sa;
  const double s = p_.anisoelastic;
  const bool white = white_sigma_ > 0, markov = p_.markov_sigma > 0;
  for (std::size_t k = 0; k < current.size(); ++k) {
    double random = 0.0;
    if (white) random += white_sigma_ * white_.Gaussian();
    if (markov) {
      markov_ = started_ ? phi_ * markov_ + drive_sigma_ * markov_stream_.Gaussian()
                         : p_.markov_sigma * markov_stream_.Gaussian();
      started_ = true;
      random += markov_;
    }
    last_random_drift_ = random;
    current[k] = gain_ * (w_ia[k] + r + us * a_i[k] + ui * a_s[k] + s * a_i[k] * a_s[k] + random);
  }
}

}  // namespace gyrolab::instruments
