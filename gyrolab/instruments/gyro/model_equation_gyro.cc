#include "gyrolab/instruments/gyro/model_equation_gyro.h"

#include <Eigen/Core>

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
                                                           const std::string& name) {
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<ModelEquationCapture>("capture", p));
  const std::string random_drift = AddRandomDrift(b, p);
  b.Connect(random_drift, "y", "capture", "random_drift");
  b.ExportInput("capture", "w_ib_c", "w_ib_c");
  b.ExportInput("capture", "f_ib_c", "f_ib_c");
  b.ExportOutput("capture", "torquer_current", "torquer_current");
  b.ExportOutput(random_drift, "y", "random_drift");
  return b.Build();
}

}  // namespace gyrolab::instruments
