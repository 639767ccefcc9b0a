#pragma once
// LoadedBeam: the loaded cantilever beam of the threshold and sensitivity tests (handbook
// p. 62). The accelerometer sits at the free end of a stiff cantilever of length L and
// flexural rigidity EI; a weight of mass m at the tip bends it so the end slope is
//
//   θ = W L² / (2 EI),  W = m g_local        (Euler-Bernoulli, end load; θ ≪ 1)
//
// and the case, mounted with its HA along the beam's bending axis, tilts by θ on top of the
// base tilt α0 of the beam root (dividing-head geometry lab::HingeAxisTiltGeometry(); α0 = 0
// is the zero-g position, IA horizontal):
//   R_nc = R_nt Rz(α0 + θ) R_tc,   f_ib_c = R_ncᵀ (0, 0, −g) = g (sin(α0 + θ), cos(α0 + θ), 0)
// so a load increment Δm gives the acceleration increment ΔA_i ≈ g cos α0 Δθ (≈ g Δθ, "one
// radian is equivalent to one g"). Input: load_kg (1, tip mass, kg ≥ 0). Outputs: w_ib_c (3),
// f_ib_c (3), R_nc (9), load (1, kg), slope (1, θ rad from the nominal beam constants).
// rigidity_error is the fractional error of EI (truth; the slope readout uses the nominal).
#include <string>

#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/lab/table_geometry.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct LoadedBeamParameters {
  earth::Site site;
  TableGeometry geometry;            // default: HingeAxisTiltGeometry()
  double base_tilt_rad = 0.0;        // α0
  double length_m = 0.5;             // L
  double flexural_rigidity = 1.0e4;  // EI, N·m²
  double rigidity_error = 0.0;       // fractional error of EI (truth)
  LoadedBeamParameters();
  void Validate() const;
  // End slope for tip mass m (kg) with the nominal (true = false) or true rigidity.
  double Slope(double load_kg, bool true_rigidity = false) const;
  // Acceleration increment along IA for a tip-mass increment from m to m + Δm (nominal), m/s².
  double InputIncrement(double load_kg, double delta_kg) const;
};

class LoadedBeam final : public sim::Block {
 public:
  LoadedBeam(std::string name, const LoadedBeamParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

  static constexpr const char* kLoad = "load_kg";

 private:
  LoadedBeamParameters p_;
  Eigen::Matrix3d R_nt_, W_tc_;
  Eigen::Vector3d w_ie_n_, f_n_;
  sim::InputPort load_kg_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, load_out_, slope_out_;
};

}  // namespace gyrolab::lab
