#include "gyrolab/blocks/state_space.h"

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/linear_systems.h"

namespace gyrolab::blocks {

// The realisations here are small (a compensation network of order 1-3): plain loops over
// row-major copies beat Eigen's dynamic-size product dispatch several-fold at these sizes.
namespace {
std::vector<double> RowMajor(const Eigen::MatrixXd& M) {
  std::vector<double> out(static_cast<std::size_t>(M.size()));
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      out[static_cast<std::size_t>(i * M.cols() + j)] = M(i, j);
    }
  }
  return out;
}
}  // namespace

StateSpace::StateSpace(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                       Eigen::MatrixXd D)
    : Block(std::move(name)),
      A_(std::move(A)),
      B_(std::move(B)),
      C_(std::move(C)),
      D_(std::move(D)) {
  const std::string what = "StateSpace '" + this->name() + "'";
  Require(A_.rows() == A_.cols(), what, "A must be square");
  Require(B_.rows() == A_.rows() && C_.cols() == A_.rows(), what,
          "B rows and C columns must equal the state size");
  Require(D_.rows() == C_.rows() && D_.cols() == B_.cols() && D_.size() > 0, what,
          "D must be outputs × inputs");
  Require(A_.allFinite() && B_.allFinite() && C_.allFinite() && D_.allFinite(), what,
          "matrices must be finite");
  feedthrough_ = !D_.isZero(0.0);
  u_in_ = DeclareInputPort("u", static_cast<int>(B_.cols()), feedthrough_);
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y", static_cast<int>(C_.rows()));
  DeclareContinuousState(static_cast<int>(A_.rows()));
  a_ = RowMajor(A_);
  b_ = RowMajor(B_);
  c_ = RowMajor(C_);
  d_ = RowMajor(D_);
  n_ = static_cast<int>(A_.rows());
  m_ = static_cast<int>(B_.cols());
  p_ = static_cast<int>(C_.rows());
}

void StateSpace::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  double* y = out[y_out_].data();
  const double* x = c.xc();
  const double* u = feedthrough_ ? c.input(u_in_).data() : nullptr;
  for (int i = 0; i < p_; ++i) {
    double sum = 0.0;
    for (int j = 0; j < n_; ++j) sum += c_[static_cast<std::size_t>(i * n_ + j)] * x[j];
    if (u) {
      for (int j = 0; j < m_; ++j) sum += d_[static_cast<std::size_t>(i * m_ + j)] * u[j];
    }
    y[i] = sum;
  }
}

void StateSpace::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const double* x = c.xc();
  const double* u = c.input(u_in_).data();
  for (int i = 0; i < n_; ++i) {
    double sum = 0.0;
    for (int j = 0; j < n_; ++j) sum += a_[static_cast<std::size_t>(i * n_ + j)] * x[j];
    for (int j = 0; j < m_; ++j) sum += b_[static_cast<std::size_t>(i * m_ + j)] * u[j];
    xdot[static_cast<std::size_t>(i)] = sum;
  }
}

std::shared_ptr<StateSpace> MakeTransferFunction(std::string name, std::vector<double> numerator,
                                                 std::vector<double> denominator) {
  TransferFunction tf{Polynomial(std::move(numerator)), Polynomial(std::move(denominator))};
  tf.Validate();
  const gyrolab::StateSpace ss = Realize(tf);
  return std::make_shared<StateSpace>(std::move(name), ss.A, ss.B, ss.C, ss.D);
}

std::shared_ptr<StateSpace> MakeLeadLag(std::string name, double gain, double lead_time_s,
                                        double lag_time_s) {
  Require(lag_time_s > 0 && lead_time_s >= 0, "LeadLag '" + name + "'",
          "needs lag time > 0 s and lead time >= 0 s");
  return MakeTransferFunction(std::move(name), {gain * lead_time_s, gain}, {lag_time_s, 1.0});
}

}  // namespace gyrolab::blocks
