#pragma once

#include <optional>

#include "model/parameters.h"

// Closed-form results of the paper. Each returns NaN (or nullopt) where the
// result does not exist, never a made-up value.
namespace spp::analysis {

// gamma_c = kappa^2 / (ab) + kappa / 2 = kappa (1 + B) / (2 B), eq (1.7).
double gammaC(const model::Parameters& p);

// Speed of the free straight motion, v^2 = gamma / (1 + B) (0 < gamma < gamma_c).
double freeStraightSpeed(const model::Parameters& p);

// The free circular motion (g = h = 0, gamma > gamma_c):
// v^2 = gamma - kappa/2, s = v sqrt(b/a), cos 2psi = kappa s / (b v^2), and its
// angular frequency omega0 = |dphi/dt| = |a/2| s |sin 2psi|. psi is the root in
// [0, pi/2]; the counter-rotating orbit has pi - psi.
struct CircularMotion {
  double v;
  double s;
  double psi;
  double omega0;
};
std::optional<CircularMotion> freeCircularMotion(const model::Parameters& p);

// Speed of the straight-falling motion: the positive root of
// (1 + B) v^3 - gamma v - g = 0, eq (N1.3).
double fallingSpeed(const model::Parameters& p);

// The Hopf line of the straight-falling motion, eq (N1.5):
// g* = 2B (gamma - gamma_c) / (1 - B) * sqrt((gamma - kappa) / (1 - B)).
// NaN where (gamma - kappa) / (1 - B) <= 0 or g* <= 0 (no bifurcation, eq N1.6).
double hopfForceGravity(const model::Parameters& p);

// h_H = |b| (gamma - gamma_c): Hopf line of the straight motion under the
// electric-like force (from eq 3-2.10 with a < 0); NaN for gamma <= gamma_c.
double hopfForceElectric(const model::Parameters& p);

// h* = |b| gamma, eq (3-2.100): n turns from perpendicular to parallel to v.
double elongationFlipForce(const model::Parameters& p);

// h_p = -|b| gamma / B, eq (3-2.19): the pitchfork from the motionless state
// (gamma < 0); NaN for gamma >= 0.
double pitchforkForce(const model::Parameters& p);

// v_pf = sqrt((gamma + h B / |b|) / (1 + B)), eq (3-2.20); NaN below h_p.
double pitchforkSpeed(const model::Parameters& p);

}  // namespace spp::analysis
