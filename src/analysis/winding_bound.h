#pragma once

#include "model/reduced_model.h"

// Where the two-variable phi-psi equations (sections 6 and 7) cannot have an
// orbit that winds in phi (circular, circular-drift): a cheap test that spares
// classifying runs where such a motion cannot be.
namespace spp::analysis {

// false only where no orbit of the reduced equations can wind in phi. An orbit
// winding with phi increasing crosses every phi, so for every phi some psi
// must have dphi/dt = F(phi, psi) > 0 (decreasing: F < 0); at a phi where
// F <= 0 (and one where F >= 0) for every psi, neither can exist. Sampled on
// a grid with a margin for what F does between samples (winding_bound.cpp),
// so that it errs towards true.
bool windingPossible(const model::ReducedModel& model);

}  // namespace spp::analysis
