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
  DeclareInputPort("w_ib_c", 3);
  DeclareInputPort("f_ib_c", 3);
  DeclareInputPort("random_drift", 1);
  DeclareTimeInvariantOutputs();
  DeclareOutputPort("torquer_current");
}

void ModelEquationCapture::CalcOutputs(const sim::BlockContext& c,
                                       const sim::BlockOutputs& out) const {
  const Eigen::Map<const Eigen::Vector3d> w(c.input(0).data());
  const Eigen::Map<const Eigen::Vector3d> f(c.input(1).data());
  out.scalar(0) = CaptureCurrent(p_, SensedRate(p_, w, f) + c.scalar_input(2));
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
