#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "analysis/equilibrium_continuation.h"
#include "analysis/motion_classifier.h"
#include "analysis/two_parameter.h"
#include "model/full_model.h"
#include "model/parameter_info.h"

// Pseudo-arclength continuation of periodic orbits of the full model's
// (v1, v2, S11, S12) equations (zigzag-1, zigzag-2, circular-drift; the
// position drifts and is left out) by single shooting, with the Floquet
// multipliers of every orbit and the special points of a branch of cycles:
// fold of cycles, period doubling, torus (Neimark-Sacker), and the approach
// to a homoclinic orbit, where the period grows without bound.
//
// Unknowns Y = (u0, T, p): a point of the orbit, its period, the parameter.
// Equations: phi_T(u0; p) - u0 = 0, the phase condition f(u0*) . (u0 - u0*) = 0
// against the previous orbit's point u0*, and the arclength condition. The
// flow phi_T and its derivatives (the monodromy matrix M = d phi / d u0, and
// d phi / d p) come from one RK4 integration of the variational equations
// with a fixed number of steps; the derivatives are those of the discrete
// map, so Newton's method converges on it as on the exact one.
namespace spp::analysis {

struct OrbitPoint {
  double param = 0.0;
  // u0, on the orbit: (v1, v2, S11, S12), or (phi, psi) for the reduced equations.
  Eigen::VectorXd state;
  double period = 0.0;
  // The nontrivial multipliers (the trivial one, closest to 1, apart).
  Eigen::VectorXcd multipliers;
  // The reduced equations' turns per period: phi gains 2 pi winding[0], psi
  // pi winding[1] (0, 0 for a closed loop and for the full equations).
  std::array<int, 2> winding{0, 0};
  std::complex<double> trivial = 1.0;
  bool stable = false;  // every nontrivial |mu| < 1
  double vMean = 0.0, sMean = 0.0;
  // The centre's displacement over a period, (X, Y): the drift.
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  Classification motion;  // the classifier's name for the orbit, run for a few periods
  double largestMultiplier() const { return multipliers.cwiseAbs().maxCoeff(); }
};

// kBranchPoint: a real multiplier through +1 where the branch does not turn
// (no fold of cycles), so another branch of orbits crosses it there (the
// symmetry-breaking pitchfork of cycles of the mirror-symmetric zigzag-2).
enum class OrbitSpecialType { kFoldOfCycles, kPeriodDoubling, kTorus, kHomoclinic, kBranchPoint };
// "fold-of-cycles", "period-doubling", "torus", "homoclinic", "branch-point"
std::string_view toString(OrbitSpecialType t);

struct OrbitSpecialPoint {
  OrbitSpecialType type = OrbitSpecialType::kFoldOfCycles;
  OrbitPoint at;  // for a homoclinic end: the last orbit, with param the extrapolated end
  std::size_t after = 0;
};

struct OrbitBranch {
  std::vector<OrbitPoint> points;
  std::vector<OrbitSpecialPoint> special;
  std::string stop;
};

// The branch through the periodic orbit near (start, period) at base's value
// of `parameter`, followed towards settings.to. Throws std::invalid_argument
// where shooting finds no orbit there.
// The small orbit born at a Hopf point (hopfState, an equilibrium at
// `parameter` = hopfValue, others as in base, a complex pair i omega on the
// imaginary axis): guessed as x_H + amplitude Re q (q the pair's
// eigenvector, its phase turned so that Re q and Im q are orthogonal, Re q
// of unit length), period 2 pi / omega, then converged by shooting with the
// parameter free and the amplitude held: Re q . (u0 - x_H) = amplitude. The
// parameter lands where the orbit of that size is, on the side of the Hopf
// point the orbit exists on. Throws std::invalid_argument where the state
// has no complex pair or shooting does not converge.
struct OrbitGuess {
  double param = 0.0;
  Eigen::VectorXd state;
  double period = 0.0;
};
OrbitGuess orbitNearHopf(const model::Parameters& base, const model::ParameterInfo& parameter,
                         const model::FullModel::Core& hopfState, double hopfValue,
                         double amplitude);

// The orbit of twice the period born at a period doubling (state, period:
// the orbit at `parameter` = value, a real multiplier -1): guessed as
// u0 + offset w, w the unit eigenvector of M's multiplier nearest -1,
// period 2T, then converged by shooting with the parameter free and
// w . (u0' - u0) = offset held (the hyperplane normal to the new branch's
// tangent). The old orbit run twice solves the same equations, and its
// branch crosses that plane O(offset) away in the parameter (the doubled
// one O(offset^2)): an orbit found back at its start half its period on
// (that one run twice, or a lower orbit of a cascade run 2^k times) is
// refused, as is no convergence, and the offset, `amplitude` at first, is
// cut tenfold, at most twice. Throws std::invalid_argument where shooting
// finds no orbit at the point (or it blows up), where none of its
// multipliers is within 1e-3 of -1, or where no doubled orbit is found.
// The full equations only: in the plane of the reduced ones an orbit has one
// nontrivial multiplier, det M > 0, and none doubles.
OrbitGuess orbitNearPeriodDoubling(const model::Parameters& base,
                                   const model::ParameterInfo& parameter,
                                   const model::FullModel::Core& state, double period, double value,
                                   double amplitude);

// The orbit of the other branch at a branch point of cycles (state,
// period: the orbit at `parameter` = value, its own mirror image half a
// period on, its half-period map's multiplier -1): guessed as u0 +
// amplitude w, w the unit eigenvector of that multiplier (the direction that
// breaks the mirror symmetry), the same period, then converged by shooting
// with the parameter free and w . (u0' - u0) = amplitude held. Throws
// std::invalid_argument where the orbit keeps no mirror, its half map has
// no multiplier within 1e-3 of -1, or shooting does not converge. The full
// equations only.
OrbitGuess orbitNearCycleBranchPoint(const model::Parameters& base,
                                     const model::ParameterInfo& parameter,
                                     const model::FullModel::Core& state, double period,
                                     double value, double amplitude);

// The branch from (start, period), converged by shooting at base's value.
// An orbit that is its own mirror image half a period on under one mirror
// (the zigzags) is followed on that mirror's half-period map, whose solutions are the
// symmetric orbits alone: regular at the pitchfork of cycles that breaks
// the mirror (a branch point: the half map's multiplier through -1), where
// the full period's equations are singular and their corrector can take
// the other branch. Such a branch ends before its largest multiplier
// passes 1e6.
OrbitBranch continueOrbit(const model::Parameters& base, const model::ParameterInfo& parameter,
                          const model::FullModel::Core& start, double period,
                          const ContinuationSettings& settings);

// The same for the reduced two-variable equations, u0 = (phi, psi). The
// angles wind: the orbit through `start` closes with phi_T = phi_0 + 2 pi m,
// psi_T = psi_0 + pi n, the turns (m, n) taken from one period's run from the
// start and held along the branch (a circular-drift orbit has m = +-1).
OrbitGuess reducedOrbitNearHopf(const model::Parameters& base,
                                const model::ParameterInfo& parameter,
                                const Eigen::Vector2d& hopfState, double hopfValue,
                                double amplitude);
OrbitBranch continueReducedOrbit(const model::Parameters& base,
                                 const model::ParameterInfo& parameter,
                                 const Eigen::Vector2d& start, double period,
                                 const ContinuationSettings& settings);

// A fold of cycles, period doubling, torus or branch point (the orbit
// `state`, `period` at `parameter` = value) followed in (parameter, param2)
// until param2 reaches settings.to: unknowns (u0, T, p, q), the orbit's
// equations and one test function of the monodromy (orbit_continuation.cpp
// says which), its derivatives by central differences. A branch point is
// followed where the orbit is its own mirror image half a period on (the
// electric zigzag-2: the pitchfork of cycles breaks that symmetry), on the
// half-period map, which is regular there. Throws std::invalid_argument
// where the point is not one to the tolerance, for a homoclinic end, or for
// a branch point of an orbit without such a mirror.
// The full equations only (continuation_run refuses reduced scenes).
SpecialLine continueOrbitSpecialLine(const model::Parameters& base,
                                     const model::ParameterInfo& parameter,
                                     const model::ParameterInfo& param2, OrbitSpecialType type,
                                     const model::FullModel::Core& state, double period,
                                     double value, const ContinuationSettings& settings);

}  // namespace spp::analysis
