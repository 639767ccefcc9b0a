#include "gyrolab/lab/loaded_beam.h"

#include <cmath>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/lab/added_weight.h"

namespace gyrolab::lab {

LoadedBeamParameters::LoadedBeamParameters() : geometry(HingeAxisTiltGeometry()) {}

void LoadedBeamParameters::Validate() const {
  site.Validate();
  geometry.Validate("loaded beam");
  Require(std::isfinite(base_tilt_rad), "loaded beam base_tilt", "must be finite");
  Require(std::isfinite(length_m) && length_m > 0, "loaded beam length_m", "must be > 0");
  Require(std::isfinite(flexural_rigidity) && flexural_rigidity > 0,
          "loaded beam flexural_rigidity", "must be > 0 (E·I, N·m²)");
  Require(std::isfinite(rigidity_error) && std::fabs(rigidity_error) < 0.5,
          "loaded beam rigidity_error", "must be finite and below 0.5");
}

double LoadedBeamParameters::Slope(double load_kg, bool true_rigidity) const {
  const double ei = flexural_rigidity * (true_rigidity ? 1.0 + rigidity_error : 1.0);
  return load_kg * site.LocalGravity() * length_m * length_m / (2.0 * ei);
}

double LoadedBeamParameters::InputIncrement(double load_kg, double delta_kg) const {
  const double g = site.LocalGravity();
  return g * (std::sin(base_tilt_rad + Slope(load_kg + delta_kg)) -
              std::sin(base_tilt_rad + Slope(load_kg)));
}

LoadedBeam::LoadedBeam(std::string name, const LoadedBeamParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  R_nt_ = p_.geometry.TableToNed();
  W_tc_ = p_.geometry.Wobble() * p_.geometry.CaseToTable();
  w_ie_n_ = earth::EarthRateNed(p_.site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -p_.site.LocalGravity());
  load_kg_in_ = DeclareInputPort(kLoad, 1);
  DeclareTimeInvariantOutputs();
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  load_out_ = DeclareOutputPort("load", 1);
  slope_out_ = DeclareOutputPort("slope", 1);
}

void LoadedBeam::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double m = c.scalar_input(load_kg_in_);
  if (!(m >= 0.0 && std::isfinite(m))) {
    throw ParameterError("loaded beam '" + name() + "': tip load " + std::to_string(m) +
                         " kg must be >= 0");
  }
  const Eigen::Matrix3d R_nc = R_nt_ * Rz(p_.base_tilt_rad + p_.Slope(m, true)) * W_tc_;
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) = R_nc.transpose() * w_ie_n_;
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  out.scalar(load_out_) = m;
  out.scalar(slope_out_) = p_.Slope(m);
}

}  // namespace gyrolab::lab
