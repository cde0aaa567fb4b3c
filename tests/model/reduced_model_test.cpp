#include "model/reduced_model.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "analysis/analytic.h"
#include "model/angles.h"
#include "model/cubic.h"

namespace spp::model {
namespace {

Parameters gravity(double gamma, double kappa, double g) {
  Parameters p;
  p.gamma = gamma;
  p.kappa = kappa;
  p.g = g;
  return p;
}

Parameters electric(double gamma, double kappa, double h) {
  Parameters p;
  p.gamma = gamma;
  p.kappa = kappa;
  p.h = h;
  return p;
}

// Eqs (3-1.3)-(3-1.9), written as the paper writes them.
Eigen::Vector2d paperGravityFlow(const Parameters& p, double phi, double psi) {
  const double bb = couplingB(p), c = std::cos(2 * psi);
  const double pp = p.gamma / (3 * (1 + bb * c * c));
  const double q = p.g * std::sin(phi) / (2 * (1 + bb * c * c));
  const double v = largestNonNegativeRoot(pp, q);
  const double f = -bb * v * v * c * std::sin(2 * psi) - p.g / v * std::cos(phi);
  return {f, -0.5 * p.kappa * std::tan(2 * psi) - f};
}

// Eqs (3-2.3)-(3-2.8), written as the paper writes them.
Eigen::Vector2d paperElectricFlow(const Parameters& p, double phi, double psi) {
  const double bb = couplingB(p), c = std::cos(2 * psi), e = std::cos(2 * (phi + psi));
  const double bigGamma = p.gamma - (p.h / p.b) * bb * e * c;
  double v, s;
  if (bigGamma > 0) {
    v = std::sqrt(bigGamma / (1 + bb * c * c));
    s = (p.b * p.gamma * c + p.h * e) / (p.kappa * (1 + bb * c * c));
  } else {
    v = 0;
    s = p.h / p.kappa * e;
  }
  const double sin2 = std::sin(2 * psi);
  return {-0.5 * p.a * s * sin2, -(p.b * v * v - p.a * s * s) / (2 * s) * sin2 -
                                     p.h / (2 * s) * std::sin(2 * (phi + psi))};
}

TEST(ReducedModel, IsTheGravityReductionOfSection6) {
  const ReducedModel m(gravity(3.0, 0.2, 0.9));
  int compared = 0;
  for (double phi = 0.05; phi < kTwoPi; phi += 0.2) {
    for (double psi = 0.85; psi < 2.3; psi += 0.1) {  // inside (pi/4, 3pi/4), away from tan's poles
      const Eigen::Vector2d ref = paperGravityFlow(m.parameters(), phi, psi);
      if (!ref.allFinite()) continue;
      const Eigen::Vector2d got = m.flow(phi, psi);
      EXPECT_NEAR(got[0], ref[0], 1e-11 * (1 + std::abs(ref[0])));
      EXPECT_NEAR(got[1], ref[1], 1e-11 * (1 + std::abs(ref[1])));
      ++compared;
    }
  }
  EXPECT_GT(compared, 400);
}

TEST(ReducedModel, IsTheElectricReductionOfSection7) {
  for (double gamma : {3.0, -0.5}) {  // Gamma > 0 and, for gamma < 0, the v = 0 branch too
    const ReducedModel m(electric(gamma, 0.5, 0.6));
    for (double phi = 0.05; phi < kTwoPi; phi += 0.2) {
      for (double psi = 0.03; psi < kPi; psi += 0.1) {
        const Eigen::Vector2d ref = paperElectricFlow(m.parameters(), phi, psi);
        if (!ref.allFinite() || std::abs(ref[1]) > 1e6) continue;  // s = 0 is singular
        const Eigen::Vector2d got = m.flow(phi, psi);
        EXPECT_NEAR(got[0], ref[0], 1e-10 * (1 + std::abs(ref[0])));
        EXPECT_NEAR(got[1], ref[1], 1e-10 * (1 + std::abs(ref[1])));
      }
    }
  }
}

TEST(ReducedSModel, IsTheThreeVariableReductionForBothForces) {
  // Eqs (A1.1)-(A1.7) with g, and (3-2.31)-(3-2.34) with h.
  const ReducedSModel grav(gravity(3.0, 0.2, 0.9));
  const ReducedSModel elec(electric(3.0, 0.5, 0.6));
  const double a = -1.0, b = -0.5;
  for (double phi = 0.1; phi < kTwoPi; phi += 0.3) {
    for (double psi = 0.1; psi < kPi; psi += 0.3) {
      for (double s : {0.3, 1.1}) {
        {
          const Parameters& p = grav.parameters();
          const double c = std::cos(2 * psi);
          const double v =
              largestNonNegativeRoot(p.gamma / 3 - a / 6 * s * c, p.g / 2 * std::sin(phi));
          if (!(v > 0)) continue;
          const Eigen::Vector3d got = grav.flow(phi, psi, s);
          const double pull = p.g / v * std::cos(phi);
          EXPECT_NEAR(got[0], -a / 2 * s * std::sin(2 * psi) - pull, 1e-12);
          EXPECT_NEAR(got[1], -(b * v * v - a * s * s) / (2 * s) * std::sin(2 * psi) + pull, 1e-12);
          EXPECT_NEAR(got[2], -p.kappa * s + b * v * v * c, 1e-12);
        }
        {
          const Parameters& p = elec.parameters();
          const double c = std::cos(2 * psi), inner = p.gamma - a / 2 * s * c;
          const double v = inner >= 0 ? std::sqrt(inner) : 0.0;  // eq (3-2.34)
          const Eigen::Vector3d got = elec.flow(phi, psi, s);
          EXPECT_NEAR(got[0], -a / 2 * s * std::sin(2 * psi), 1e-12);
          EXPECT_NEAR(got[1],
                      -(b * v * v - a * s * s) / (2 * s) * std::sin(2 * psi) -
                          p.h / (2 * s) * std::sin(2 * (phi + psi)),
                      1e-12);
          EXPECT_NEAR(got[2], -p.kappa * s + b * v * v * c + p.h * std::cos(2 * (phi + psi)),
                      1e-12);
        }
      }
    }
  }
}

// Jacobian of (F, G) by central differences.
Eigen::Matrix2d stabilityMatrix(const ReducedModel& m, double phi, double psi) {
  const double eps = 1e-6;
  Eigen::Matrix2d l;
  l.col(0) = (m.flow(phi + eps, psi) - m.flow(phi - eps, psi)) / (2 * eps);
  l.col(1) = (m.flow(phi, psi + eps) - m.flow(phi, psi - eps)) / (2 * eps);
  return l;
}

TEST(ReducedModel, GravityFixedPointsHaveThePapersTraceAndDeterminant) {
  for (double gamma : {2.0, 3.0}) {
    // g small enough that the cubic has a positive root at (pi/2, pi/2) too
    // ("for small value of g", section 6): q0^2 < p0^3.
    const Parameters p = gravity(gamma, 0.75, 0.5);
    const ReducedModel m(p);
    const double bb = couplingB(p);
    const double p0 = gamma / (3 * (1 + bb)), q0 = p.g / (2 * (1 + bb));  // eqs (3-1.12)-(3-1.13)
    // (pi/2, pi/2): eqs (3-1.14)-(3-1.15), a saddle.
    {
      EXPECT_LT(m.flow(kPi / 2, kPi / 2).norm(), 1e-12);
      const double v = largestNonNegativeRoot(p0, q0);
      const Eigen::Matrix2d l = stabilityMatrix(m, kPi / 2, kPi / 2);
      EXPECT_NEAR(l.trace(), p.g / v - p.kappa + 2 * bb * v * v, 1e-7);
      EXPECT_NEAR(l.determinant(), -p.g * p.kappa / v, 1e-7);
    }
    // (3pi/2, pi/2): eqs (3-1.17)-(3-1.18), the straight-falling motion, with
    // v the root of eq (N1.3).
    {
      EXPECT_LT(m.flow(3 * kPi / 2, kPi / 2).norm(), 1e-12);
      const double v = largestNonNegativeRoot(p0, -q0);
      EXPECT_NEAR(v, analysis::fallingSpeed(p), 1e-13);
      const Eigen::Matrix2d l = stabilityMatrix(m, 3 * kPi / 2, kPi / 2);
      EXPECT_NEAR(l.trace(), -p.g / v - p.kappa + 2 * bb * v * v, 1e-7);
      EXPECT_NEAR(l.determinant(), p.g * p.kappa / v, 1e-7);
    }
  }
}

TEST(ReducedModel, GravityTraceVanishesOnTheHopfLine) {
  for (double gamma : {2.0, 3.0, 4.0}) {
    Parameters p = gravity(gamma, 0.75, 0.0);
    p.g = analysis::hopfForceGravity(p);
    const Eigen::Matrix2d l = stabilityMatrix(ReducedModel(p), 3 * kPi / 2, kPi / 2);
    EXPECT_NEAR(l.trace(), 0.0, 1e-7) << "gamma = " << gamma;
  }
}

TEST(ReducedModel, ElectricFixedPointsHaveThePapersTraceAndDeterminant) {
  const double gamma = 3.0, kappa = 0.5;
  for (double h : {0.6, 1.3, 2.0}) {  // both sides of h* = |b| gamma = 1.5
    const Parameters p = electric(gamma, kappa, h);
    const ReducedModel m(p);
    const double bb = couplingB(p), gc = analysis::gammaC(p);
    for (int n = 0; n < 4; ++n) {
      const double phi = n * kPi / 2;
      // s > 0 fixes psi0: pi/2 for n = 1, 3; for n = 0, 2 eq (3-2.100), pi/2
      // below h* and 0 above.
      const bool flipped = n % 2 == 0 && h > analysis::elongationFlipForce(p);
      const double psi0 = flipped ? 0.0 : kPi / 2;
      EXPECT_LT(m.flow(phi, psi0).norm(), 1e-12) << "n = " << n << ", h = " << h;
      EXPECT_GT(m.magnitudes(phi, psi0).s, 0.0);
      const Eigen::Matrix2d l = stabilityMatrix(m, phi, psi0);
      const double sign = n % 2 == 0 ? 1.0 : -1.0;  // eqs (3-2.10)-(3-2.11) vs (3-2.13)-(3-2.14)
      EXPECT_NEAR(l.trace(), (2 * bb * (gamma - gc) + sign * p.a * h / kappa) / (1 + bb), 1e-7)
          << "n = " << n << ", h = " << h;
      EXPECT_NEAR(l.determinant(), -sign * p.a * h, 1e-7) << "n = " << n << ", h = " << h;
    }
  }
}

}  // namespace
}  // namespace spp::model
