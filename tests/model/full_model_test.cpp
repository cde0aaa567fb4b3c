#include "model/full_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "support/tolerances.h"

namespace spp::model {
namespace {

// Eqs (1.1)-(1.2) written literally with 2x2 matrices: the reference against
// which the two-component storage of S is checked.
struct MatrixForm {
  Eigen::Vector2d dv;
  Eigen::Matrix2d dS;
};
MatrixForm matrixForm(const Parameters& p, const Eigen::Vector2d& v, const Eigen::Matrix2d& S) {
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d E(1.0, 0.0), gvec(0.0, -p.g);
  const Eigen::Matrix2d Q = p.h * (E * E.transpose() - 0.5 * E.squaredNorm() * I);
  MatrixForm out;
  out.dv = p.gamma * v - v.squaredNorm() * v - p.a * S * v + gvec;
  out.dS = -p.kappa * S + p.b * (v * v.transpose() - 0.5 * v.squaredNorm() * I) + Q;
  return out;
}

Parameters someParameters() {
  Parameters p;
  p.gamma = 1.7;
  p.kappa = 0.4;
  p.a = -1.1;
  p.b = -0.6;
  p.g = 0.8;
  p.h = 0.35;
  return p;
}

TEST(FullModel, MatchesTheMatrixEquationsAndKeepsSTracelessAndSymmetric) {
  const Parameters p = someParameters();
  const FullModel model(p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 100; ++i) {
    FullModel::State y;
    y << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
    FullModel::State d;
    model.derivative(y, d);
    Eigen::Matrix2d S;
    S << y[FullModel::kS11], y[FullModel::kS12], y[FullModel::kS12], -y[FullModel::kS11];
    const MatrixForm ref = matrixForm(p, y.segment<2>(FullModel::kV1), S);
    EXPECT_NEAR(ref.dS.trace(), 0.0, test::kRoundOff) << "dS/dt is traceless";
    EXPECT_NEAR(ref.dS(0, 1) - ref.dS(1, 0), 0.0, test::kRoundOff) << "and symmetric";
    EXPECT_NEAR(d[FullModel::kV1], ref.dv[0], test::kRoundOff);
    EXPECT_NEAR(d[FullModel::kV2], ref.dv[1], test::kRoundOff);
    EXPECT_NEAR(d[FullModel::kS11], ref.dS(0, 0), test::kRoundOff);
    EXPECT_NEAR(d[FullModel::kS12], ref.dS(0, 1), test::kRoundOff);
    EXPECT_DOUBLE_EQ(d[FullModel::kX], y[FullModel::kV1]);
    EXPECT_DOUBLE_EQ(d[FullModel::kY], y[FullModel::kV2]);
  }
}

TEST(FullModel, AnalyticJacobianMatchesCentralDifferences) {
  const FullModel model(someParameters());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 50; ++i) {
    const FullModel::Core c(u(rng), u(rng), u(rng), u(rng));
    const FullModel::Jacobian j = model.jacobian(c);
    const double eps = 1e-6;
    for (int k = 0; k < 4; ++k) {
      FullModel::Core plus = c, minus = c;
      plus[k] += eps;
      minus[k] -= eps;
      const FullModel::Core column =
          (model.coreDerivative(plus) - model.coreDerivative(minus)) / (2 * eps);
      // Central differences of a cubic: error eps^2 * |third derivative| ~ 1e-11.
      EXPECT_LT((column - j.col(k)).cwiseAbs().maxCoeff(), 1e-8) << "column " << k;
    }
  }
}

TEST(FullModel, FlagsNonFiniteAndRunawayStates) {
  FullModel::State y = FullModel::State::Constant(0.5);
  EXPECT_TRUE(FullModel::isRegular(y));
  y[FullModel::kX] = 1e30;  // a long drift is not a failure
  EXPECT_TRUE(FullModel::isRegular(y));
  y[FullModel::kV2] = 1e9;
  EXPECT_FALSE(FullModel::isRegular(y));
  y[FullModel::kV2] = std::nan("");
  EXPECT_FALSE(FullModel::isRegular(y));
}

}  // namespace
}  // namespace spp::model
