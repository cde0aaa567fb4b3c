#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "model/full_model.h"
#include "model/parameter_info.h"

// Pseudo-arclength continuation of the equilibria of the full model's
// (v1, v2, S11, S12) equations (straight motions, the motionless state) in
// any one of the model's numbers, with the eigenvalues at every point and the
// special points located on the way: Hopf (a complex pair crosses the
// imaginary axis), fold (the branch turns back in the parameter) and branch
// point (another branch of equilibria crosses it: the pitchfork from the
// motionless state at h_p).
//
// Unknowns X = (v1, v2, S11, S12, p). Each step predicts along the unit
// tangent t (the null vector of [J | dF/dp]) and corrects by Newton's method
// on F(X) = 0 with t . (X - X_predicted) = 0, which passes folds. The step
// grows after easy corrections and halves after hard ones.
namespace spp::analysis {

struct ContinuationSettings {
  double to = 0.0;         // the parameter value to reach
  double step = 0.01;      // the first arclength step
  double minStep = 1e-7;   // below it the branch is given up
  double maxStep = 0.05;   // the largest step, so that no special point is stepped over unseen
  int maxPoints = 20000;   // a bound on the work, never reached by the paper's branches
  double tolerance = 1e-11;  // Newton: |F| and the last correction
  // A special point's name ("hopf", "torus", ...): the branch ends at the
  // first one it passes, that point its last (a line is to start there, and
  // an orbit followed far beyond can be minutes of work). Empty: none.
  std::string_view stopAt = {};
};

enum class SpecialType { kHopf, kFold, kBranchPoint };
std::string_view toString(SpecialType t);  // "hopf", "fold", "branch-point"

// The state has the equations' size: (v1, v2, S11, S12) for the full ones,
// (phi, psi) for the reduced ones.
struct EquilibriumPoint {
  double param = 0.0;
  Eigen::VectorXd state;
  Eigen::VectorXcd eigenvalues;
  bool stable = false;  // every eigenvalue's real part < 0
  double speed = 0.0;        // |v|
  double deformation = 0.0;  // s
};

struct SpecialPoint {
  SpecialType type = SpecialType::kHopf;
  EquilibriumPoint at;
  std::size_t after = 0;  // the branch point index it lies beyond
};

struct EquilibriumBranch {
  std::vector<EquilibriumPoint> points;
  std::vector<SpecialPoint> special;
  std::string stop;  // why it ended: "reached 1.5", "no convergence at g = ..."
};

// The branch through the equilibrium near `start` at base's value of
// `parameter`, followed towards settings.to. Throws std::invalid_argument
// where Newton's method finds no equilibrium near `start`, or where it is
// not isolated (the free particle's straight motion turns with v).
EquilibriumBranch continueEquilibrium(const model::Parameters& base,
                                      const model::ParameterInfo& parameter,
                                      const model::FullModel::Core& start,
                                      const ContinuationSettings& settings);

// The same for the reduced two-variable equations, unknowns (phi, psi, p):
// the fixed points of (F, G), the reduced model's straight motions.
EquilibriumBranch continueReducedEquilibrium(const model::Parameters& base,
                                             const model::ParameterInfo& parameter,
                                             const Eigen::Vector2d& start,
                                             const ContinuationSettings& settings);

// The other branch through a branch point (`state` at `parameter` = value,
// base's other numbers), followed towards settings.to. There the null space
// of [J | dF/dp] is 2-d and holds both branches' tangents; the followed
// one's is found by Newton's method at value +- 1e-4 from the point (it
// lands on the branch that passes through, the other one being a
// pitchfork's parabola or a transcritical crossing's other line), and the
// new branch starts along the null direction orthogonal to it, corrected
// kBranchOffset from the point in the hyperplane normal to that direction.
// Throws std::invalid_argument where the point is no branch point (a 1-d
// null space) or the new branch is not found.
inline constexpr double kBranchOffset = 1e-2;
EquilibriumBranch continueFromBranchPoint(const model::Parameters& base,
                                          const model::ParameterInfo& parameter,
                                          const model::FullModel::Core& state, double value,
                                          const ContinuationSettings& settings);
// The same for the reduced equations, state (phi, psi).
EquilibriumBranch continueReducedFromBranchPoint(const model::Parameters& base,
                                                 const model::ParameterInfo& parameter,
                                                 const Eigen::Vector2d& state, double value,
                                                 const ContinuationSettings& settings);

}  // namespace spp::analysis
