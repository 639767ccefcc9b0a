#include "gyrolab/instruments/gyro/model_equation_gyro.h"

#include <vector>

#include <Eigen/Core>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/instruments/gyro/model_equation.h"
#include "gyrolab/instruments/gyro/random_drift.h"

namespace gyrolab::instruments {

ModelEquationCapture::ModelEquationCapture(std::string name,
                                           const FloatedGyroParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3);
  random_drift_in_ = DeclareInputPort("random_drift", 1);
  DeclareTimeInvariantOutputs();
  torquer_current_out_ = DeclareOutputPort("torquer_current");
}

void ModelEquationCapture::CalcOutputs(const sim::BlockContext& c,
                                       const sim::BlockOutputs& out) const {
  const Eigen::Map<const Eigen::Vector3d> w(c.input(w_ib_c_in_).data());
  const Eigen::Map<const Eigen::Vector3d> f(c.input(f_ib_c_in_).data());
  out.scalar(torquer_current_out_) =
      CaptureCurrent(p_, SensedRate(p_, w, f) + c.scalar_input(random_drift_in_));
}

std::shared_ptr<const sim::Diagram> BuildModelEquationGyro(const FloatedGyroParameters& p,
                                                           const std::string& name,
                                                           const DriftFaults& faults) {
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<ModelEquationCapture>("capture", p));
  const std::string random_drift = AddRandomDrift(b, p);
  b.ExportInput("capture", "w_ib_c", "w_ib_c");
  b.ExportInput("capture", "f_ib_c", "f_ib_c");
  if (faults.any()) {
    b.Add(std::make_shared<DriftFaultsBlock>("faults", faults));
    b.Add(std::make_shared<blocks::Summer>("total_drift", std::vector<double>{1.0, 1.0}));
    b.Connect(random_drift, "y", "total_drift", "in0");
    b.Connect("faults", "fault_drift", "total_drift", "in1");
    b.Connect("total_drift", "y", "capture", "random_drift");
    b.ExportInput("faults", "f_ib_c", "f_ib_c");
    b.ExportOutput("faults", "fault_drift", "fault_drift");
  } else {
    b.Connect(random_drift, "y", "capture", "random_drift");
  }
  b.ExportOutput("capture", "torquer_current", "torquer_current");
  b.ExportOutput(random_drift, "y", "random_drift");
  return b.Build();
}

}  // namespace gyrolab::instruments
