#include "gyrolab/instruments/electronics/pickoff.h"

#include <cmath>

#include "gyrolab/core/contracts.h"

namespace gyrolab::instruments {

MicrosynPickoff::MicrosynPickoff(std::string name, double gradient_v_per_rad, double null_offset_v)
    : Block(std::move(name)), gradient_(gradient_v_per_rad), offset_(null_offset_v) {
  Require(gradient_ > 0 && std::isfinite(gradient_), this->name() + ".gradient",
          "must be > 0 V/rad");
  Require(std::isfinite(offset_), this->name() + ".null_offset", "must be finite");
  theta_in_ = DeclareInputPort("theta");
  DeclareTimeInvariantOutputs();
  voltage_out_ = DeclareOutputPort("voltage");
}

void MicrosynPickoff::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(voltage_out_) = gradient_ * c.scalar_input(theta_in_) + offset_;
}

DcTorquer::DcTorquer(std::string name, double scale_factor_n_m_per_a, double cubic_per_a2)
    : Block(std::move(name)), scale_(scale_factor_n_m_per_a), cubic_(cubic_per_a2) {
  Require(scale_ > 0 && std::isfinite(scale_), this->name() + ".scale_factor", "must be > 0 N·m/A");
  Require(std::isfinite(cubic_), this->name() + ".cubic_nonlinearity", "must be finite");
  current_in_ = DeclareInputPort("current");
  DeclareTimeInvariantOutputs();
  torque_out_ = DeclareOutputPort("torque");
}

void DcTorquer::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double i = c.scalar_input(current_in_);
  out.scalar(torque_out_) = -scale_ * (i + cubic_ * i * i * i);
}

}  // namespace gyrolab::instruments
