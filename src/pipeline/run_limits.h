#pragma once

#include "scene/scene.h"

// Checks of what a command will do with a scene, made before any work: the
// counts it derives, in floating point, against their limits. Each failure is
// an InputError at the scene key to blame.
namespace spp::pipeline {

// A classification integrates transient + duration at most kClassifyTimeLimit
// and keeps the window's samples (every 0.01).
void checkClassifiable(const scene::Scene& scene);

// A phase portrait keeps every sample (every 0.01) of its window's curves.
void checkPortrait(const scene::Scene& scene);

}  // namespace spp::pipeline
