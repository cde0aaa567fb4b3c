#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "model/angles.h"
#include "model/full_model.h"
#include "model/parameters.h"
#include "model/polar_view.h"
#include "model/reduced_model.h"

// The two sets of equations that continuation follows, behind one face, so
// that equilibrium_continuation.cpp and orbit_continuation.cpp hold each
// algorithm once: the state u of the flow, du/dt, its Jacobian, and what a
// branch reports of a state (speed, deformation, the classifier's sample).
namespace spp::analysis::flows {

// The full (v1, v2, S11, S12) equations (1.1)-(1.2).
struct Full {
  static constexpr int kDim = 4;
  // Every number of the model enters the equations linearly, so a central
  // difference in it is exact but for rounding at any step: a wide one.
  static constexpr bool kLinearInParameters = true;
  using U = Eigen::Matrix<double, kDim, 1>;
  using J = Eigen::Matrix<double, kDim, kDim>;

  explicit Full(const model::Parameters& p) : model(p) {}
  U derivative(const U& u) const { return model.coreDerivative(u); }
  J jacobian(const U& u) const { return model.jacobian(u); }
  Eigen::Vector2d velocity(const U& u) const { return u.head<2>(); }
  double speed(const U& u) const { return u.head<2>().norm(); }
  // S = s (n n - I/2): |(S11, S12)| = s / 2.
  double deformation(const U& u) const { return 2.0 * u.tail<2>().norm(); }
  model::PolarState polar(const U& u) const { return model::PolarView()(u[0], u[1], u[2], u[3]); }
  static bool runaway(const U& u) { return u.norm() > model::FullModel::kRunaway; }
  // No variable is an angle: an orbit closes with u_T = u_0.
  static constexpr std::array<double, kDim> kPeriods{0.0, 0.0, 0.0, 0.0};
  // The mirror images (v, S) may have, as signs of (v1, v2, S11, S12): across
  // the y axis (x -> -x), across the x axis, and v -> -v (a half turn, which
  // leaves S as it is). Which of them the equations keep depends on the
  // forces (gravity along -y keeps the first; the electric force along the
  // x axis all three): isMirrorOf tells.
  static constexpr std::array<std::array<double, kDim>, 3> kMirrors{{
      {-1.0, 1.0, 1.0, -1.0},
      {1.0, -1.0, 1.0, -1.0},
      {-1.0, -1.0, 1.0, 1.0},
  }};

  model::FullModel model;
};

// The two-variable reduced equations (F, G) of sections 6-7, u = (phi, psi).
struct Reduced {
  static constexpr int kDim = 2;
  // v is a root of a cubic in the force: a derivative in a number of the
  // model needs a narrow difference.
  static constexpr bool kLinearInParameters = false;
  using U = Eigen::Matrix<double, kDim, 1>;
  using J = Eigen::Matrix<double, kDim, kDim>;

  explicit Reduced(const model::Parameters& p) : model(p) {}
  U derivative(const U& u) const { return model.flow(u[0], u[1]); }
  // Central differences: the slaved v and s make the analytic form long, and
  // with h = 1e-6 the error (1e-10) leaves Newton's method converging.
  J jacobian(const U& u) const {
    J m;
    for (int k = 0; k < kDim; ++k) {
      U up = u, down = u;
      up[k] += kStep;
      down[k] -= kStep;
      m.col(k) = (derivative(up) - derivative(down)) / (2.0 * kStep);
    }
    return m;
  }
  Eigen::Vector2d velocity(const U& u) const {
    return model.magnitudes(u[0], u[1]).v * Eigen::Vector2d(std::cos(u[0]), std::sin(u[0]));
  }
  double speed(const U& u) const { return model.magnitudes(u[0], u[1]).v; }
  double deformation(const U& u) const { return model.magnitudes(u[0], u[1]).s; }
  model::PolarState polar(const U& u) const {
    const model::SlavedMagnitudes m = model.magnitudes(u[0], u[1]);
    return {.v = m.v, .phi = u[0], .s = m.s, .theta = u[0] + u[1], .psi = u[1]};
  }
  static bool runaway(const U& u) { return !u.allFinite(); }
  // The flow repeats when phi gains 2 pi (v's direction) and psi pi (the
  // long axis has no head): an orbit closes with u_T = u_0 + (2 pi m, pi n).
  static constexpr std::array<double, kDim> kPeriods{model::kTwoPi, model::kPi};

  static constexpr double kStep = 1e-6;
  model::ReducedModel model;
};

// The step of the central difference in a number of the model.
template <class Flow>
double parameterStep(double value) {
  return (Flow::kLinearInParameters ? 0.5 : 1e-6) * (1.0 + std::abs(value));
}

}  // namespace spp::analysis::flows
