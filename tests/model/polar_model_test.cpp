#include "model/polar_model.h"

#include <gtest/gtest.h>

#include "model/full_model.h"
#include "model/polar_view.h"
#include "support/trajectory.h"

namespace spp::model {
namespace {

// The tensor form and the polar form (1.3)-(1.6) are the same equations where
// v, s > 0: integrated from the same state they must give the same trajectory.
void expectSameTrajectory(const Parameters& p, double v, double phi, double s, double theta) {
  const TensorComponents t = toTensor(v, phi, s, theta);
  FullModel::State tensor;
  tensor << 0.0, 0.0, t.v1, t.v2, t.s11, t.s12;
  PolarModel::State polar;
  polar << 0.0, 0.0, v, phi, s, theta;
  for (double tEnd : {5.0, 20.0, 60.0}) {
    const FullModel::State a = test::dopri5To(FullModel(p), tensor, tEnd);
    const PolarModel::State b = test::dopri5To(PolarModel(p), polar, tEnd);
    ASSERT_GT(b[PolarModel::kV], 0.0);
    ASSERT_GT(b[PolarModel::kS], 0.0);
    const TensorComponents tb =
        toTensor(b[PolarModel::kV], b[PolarModel::kPhi], b[PolarModel::kS], b[PolarModel::kTheta]);
    // Both runs at rtol 1e-11; over t = 60 their global errors stay below 1e-7.
    EXPECT_NEAR(a[FullModel::kV1], tb.v1, 1e-7) << "t = " << tEnd;
    EXPECT_NEAR(a[FullModel::kV2], tb.v2, 1e-7) << "t = " << tEnd;
    EXPECT_NEAR(a[FullModel::kS11], tb.s11, 1e-7) << "t = " << tEnd;
    EXPECT_NEAR(a[FullModel::kS12], tb.s12, 1e-7) << "t = " << tEnd;
    EXPECT_NEAR(a[FullModel::kX], b[PolarModel::kX], 1e-6) << "t = " << tEnd;
    EXPECT_NEAR(a[FullModel::kY], b[PolarModel::kY], 1e-6) << "t = " << tEnd;
  }
}

TEST(PolarModel, AgreesWithTheTensorFormUnderGravity) {
  Parameters p;
  p.gamma = 3.0;
  p.kappa = 0.2;
  p.g = 0.9;
  expectSameTrajectory(p, 0.8, 0.4, 0.6, 2.0);
}

TEST(PolarModel, AgreesWithTheTensorFormUnderTheElectricForce) {
  Parameters p;
  p.gamma = 3.0;
  p.kappa = 0.5;
  p.h = 0.6;
  expectSameTrajectory(p, 1.1, 2.5, 0.9, 0.3);
}

TEST(PolarModel, AgreesWithTheTensorFormUnderBothForces) {
  Parameters p;
  p.gamma = 1.2;
  p.kappa = 0.75;
  p.g = 0.4;
  p.h = 0.3;
  expectSameTrajectory(p, 0.9, 5.0, 0.5, 1.0);
}

}  // namespace
}  // namespace spp::model
