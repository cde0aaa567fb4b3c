#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/parameters.h"
#include "model/reduced_model.h"

// The loop of a saddle of the reduced phi-psi equations (sections 6 and 7)
// round the cylinder: the orbit that leaves the saddle and comes back to its
// image one turn in phi on. A winding orbit of the reduced equations
// (circular-drift under the gravity-like force, circular under the
// electric-like one) ends on such a loop as the force grows: the line
// between it and zigzag-1 in Figs 1(a), 1(b) and 6 is where one exists. A
// loop is the zero of a regular function of the parameters, its split, so
// that it is followed from one value to the next by a root finder: no
// classifying run near the line, where the periods grow without bound.
namespace spp::analysis {

// A saddle and the sense its loop turns in phi.
struct SaddleLoop {
  Eigen::Vector2d saddle = Eigen::Vector2d::Zero();  // (phi, psi)
  int winding = 1;                                   // +1: phi increasing; -1: decreasing
};

// The split of the loop at `model`'s parameters, the saddle refined there
// by Newton's method from loop.saddle (and stored back): the psi at which
// the saddle's unstable manifold (the branch leaving in the winding sense)
// crosses the section phi = image - winding * kSectionOffset, less that of
// the image's stable manifold there, the image the saddle one turn on (phi
// + 2 pi, or + pi where the flow repeats in pi: the electric-like force's).
// Signed so that it is negative where the unstable manifold passes the
// image and winds on (the winding orbit exists), positive where it turns
// back; 1 where it turns back before the section. The difference is taken
// modulo pi, psi's period. nullopt where Newton's method finds no saddle
// near loop.saddle, or either manifold's integration fails (the flow
// singular on the way) or does not reach the section in 400 time units.
inline constexpr double kSectionOffset = 0.4;
std::optional<double> saddleLoopSplit(const model::ReducedModel& model, SaddleLoop& loop);

// The value of `y` (the others as in `base`) nearest `guess` where the
// split changes sign from passing (below) to turning back (above), to
// `tolerance`: bracketed from the guess in steps of `step`, doubling (at
// most kBracketSteps), up where the split is negative and down where it is
// positive, then the Illinois method; loop.saddle follows it. nullopt where
// no bracket is found, the split cannot be evaluated on the way, or the
// sign changes by a jump, not through zero (the split over 1e-3 at an end
// of the last bracket: a manifold turning back on one side, passing far off
// on the other).
inline constexpr int kBracketSteps = 8;
std::optional<double> saddleLoopZero(const model::Parameters& base, double model::Parameters::*y,
                                     double guess, double step, SaddleLoop& loop, double tolerance);

}  // namespace spp::analysis
