#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "analysis/equilibrium_continuation.h"
#include "analysis/hopf_curve.h"
#include "analysis/motion_classifier.h"
#include "analysis/orbit_continuation.h"
#include "model/parameter_info.h"
#include "pipeline/special_points_file.h"
#include "scene/scene.h"

// `spp continue`: the scene's attractor, simulated past its transient and
// named, converged by Newton's method (an equilibrium) or by shooting (a
// periodic orbit) and followed in one of the model's numbers
// (analysis/equilibrium_continuation.h, orbit_continuation.h), with its table
// and special points written as docs/continuation.md describes.
namespace spp::pipeline {

struct ContinuationResult {
  analysis::Classification attractor;  // what the scene's run ended in
  const model::ParameterInfo* parameter = nullptr;
  std::optional<analysis::EquilibriumBranch> equilibria;  // one of the two
  std::optional<analysis::OrbitBranch> orbits;
  std::string stop() const { return equilibria ? equilibria->stop : orbits->stop; }
  std::size_t points() const {
    return equilibria ? equilibria->points.size() : orbits->points.size();
  }
  // "hopf model.g = 0.68465...", one a special point.
  std::vector<std::string> specialLines() const;
};

// "model.g": the parameter it names, or an InputError at `origin` (the
// option that gave it) listing the keys there are and the nearest one.
const model::ParameterInfo& continuationParameter(const std::string& key, const char* origin);

// Throws scene::InputError (naming the scene's keys) where the attractor is
// neither an equilibrium nor a periodic orbit of the full equations (a
// quasi-periodic one, the free particle's circle that turns with v),
// SimulationFailure where the run blows up.
ContinuationResult continueAttractor(const scene::Scene& scene,
                                     const model::ParameterInfo& parameter, double to);

// The same in two steps, for several branches from one run: the scene's run
// classified and its end state (InputError for equations continuation does
// not follow), then the attractor found there followed to `to`, or to its
// first special point named `stopAt` ("torus") where one is given.
struct FoundAttractor {
  analysis::Classification classification;
  simulation::InitialState end;
};
FoundAttractor findAttractor(const scene::Scene& scene);
ContinuationResult continueAttractor(const scene::Scene& scene, const FoundAttractor& found,
                                     const model::ParameterInfo& parameter, double to,
                                     std::string_view stopAt = {});

// The branch that starts at a special point of an earlier run (--start):
// from a Hopf point, the periodic orbit born there (orbitNearHopf); from a
// branch point, the other branch of equilibria (continueFromBranchPoint);
// from a period doubling, the orbit of twice the period
// (orbitNearPeriodDoubling); each followed towards `to`. The scene gives
// the other numbers of the model, which must be those the point was found
// at: a Hopf or branch point that is no equilibrium of the scene's
// equations, or a period doubling no orbit of them, is refused. InputError at --start
// for a point of another parameter or of a type no branch starts at.
ContinuationResult continueFromPoint(const scene::Scene& scene,
                                     const model::ParameterInfo& parameter, double to,
                                     const StoredSpecialPoint& start);

// InputError at --param2 for a scene of the reduced equations: lines of
// special points in two parameters follow the full ones only. hopfLines and
// specialPointLines check it too; spp continue before it follows a branch.
void refuseReducedLines(const scene::Scene& scene);

// The line of each Hopf point of an equilibrium branch in (--param,
// `param2`), followed until param2 reaches `along.to` in steps up to
// `along.maxStep`; none for a branch of orbits. InputError at --param2
// where param2 is --param.
std::vector<analysis::HopfLine> hopfLines(const scene::Scene& scene,
                                          const ContinuationResult& result,
                                          const model::ParameterInfo& param2,
                                          const analysis::ContinuationSettings& along);

// Likewise the line of each fold of an equilibrium branch, or of each fold
// of cycles, period doubling, torus and branch point of a branch of orbits
// (not the homoclinic end). InputError at --param2 where one cannot be
// followed; a branch point of cycles that cannot (an orbit without a mirror
// symmetry) is warned of on stderr and left out, the others still drawn.
std::vector<analysis::SpecialLine> specialPointLines(const scene::Scene& scene,
                                                     const ContinuationResult& result,
                                                     const model::ParameterInfo& param2,
                                                     const analysis::ContinuationSettings& along);

// "fold point", "torus point", "branch point": a special point's type
// ("fold", "branch-point") in a sentence.
std::string pointWords(std::string_view type);

// name,x,y rows as `spp diagram --lines` writes them: "hopf" (then the
// others' names: "fold", "torus", ...), x the second parameter, y the first
// (Fig 1's axes for --param model.g --param2 model.gamma); a row "NAME,,"
// between two lines.
void writeHopfLines(const std::vector<analysis::HopfLine>& lines, const std::string& path,
                    const std::vector<analysis::SpecialLine>& others = {});

// 2 pi / (T omega0), omega0 the free circular motion's at the orbit's
// numbers; NaN where there is none (gamma <= gamma_c).
double omegaRatio(const analysis::OrbitPoint& p);

// parameter,branch,stable,motion,period,v_mean,s_mean,omega_over_omega0,eta,
// leading_eigenvalue,largest_multiplier: one row a point of the branch.
void writeContinuationTable(const ContinuationResult& result, const std::string& path);
// The table's header line, and a branch's rows numbered `branch`, for tables
// of several branches: as followed, from the last point to the first, or as
// followed but for the first (where another part of the line ends).
enum class RowOrder { kAsFollowed, kReversed, kAfterTheFirst };
void writeContinuationHeader(std::FILE* out);
void writeContinuationRows(std::FILE* out, const ContinuationResult& result, int branch,
                           RowOrder order);

// A JSON list of {id, type, param, value, period, eigenvalues or
// multipliers, state}: for a Hopf point the period of the orbit born there
// (2 pi / omega); for a homoclinic end the period reached.
void writeSpecialPoints(const ContinuationResult& result, const std::string& path);
// The same for lists of several branches: the branch's points appended to
// `list` (comma-separated JSON objects), numbered on from `id`, each with
// its `branch` number where one is given; then the list written as a file.
void appendSpecialPoints(const ContinuationResult& result, std::optional<int> branch, int& id,
                         std::string& list);
void writeSpecialPointList(const std::string& list, const std::string& path);

}  // namespace spp::pipeline
