#pragma once

#include <string>

#include "analysis/equilibrium_continuation.h"
#include "analysis/motion_classifier.h"
#include "model/parameter_info.h"
#include "scene/scene.h"

// `spp continue`: the scene's attractor, simulated past its transient and
// named, converged by Newton's method and followed in one of the model's
// numbers (analysis/equilibrium_continuation.h), with its table and special
// points written as docs/continuation.md describes.
namespace spp::pipeline {

struct ContinuationResult {
  analysis::Classification attractor;  // what the scene's run ended in
  const model::ParameterInfo* parameter = nullptr;
  analysis::EquilibriumBranch branch;
};

// Throws scene::InputError (naming the scene's keys) where the attractor is
// not an equilibrium of the full equations, SimulationFailure where the run
// blows up.
ContinuationResult continueAttractor(const scene::Scene& scene,
                                     const model::ParameterInfo& parameter, double to);

// parameter,branch,stable,motion,period,v_mean,s_mean,omega_over_omega0,eta,
// leading_eigenvalue,largest_multiplier: one row a point of the branch.
void writeContinuationTable(const ContinuationResult& result, const std::string& path);

// A JSON list of {id, type, param, value, period, eigenvalues, state}: the
// period is that of the orbit born at a Hopf point (2 pi / omega), else null.
void writeSpecialPoints(const ContinuationResult& result, const std::string& path);

}  // namespace spp::pipeline
