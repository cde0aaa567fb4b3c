#pragma once

#include <Eigen/Core>

#include "model/parameters.h"
#include "util/enum_names.h"

// What a run is, free of any file format: the equations, their parameters,
// the initial state, the integrator and the times. The scene layer fills it
// from a scene file; everything below the pipeline takes only this.
namespace spp::simulation {

// Which equations a run integrates.
enum class Equations {
  kFull,      // the tensor form of eqs (1.1)-(1.2)
  kReduced,   // the two-variable phi-psi equations of sections 6 and 7
  kReducedS,  // the three-variable equations that keep s
};
inline constexpr util::NameTable<Equations, 3> kEquationNames{{
    {"full", Equations::kFull},
    {"reduced", Equations::kReduced},
    {"reduced-s", Equations::kReducedS},
}};

enum class Method { kDopri5, kRk4 };
inline constexpr util::NameTable<Method, 2> kMethodNames{{
    {"dopri5", Method::kDopri5},
    {"rk4", Method::kRk4},
}};

struct InitialState {
  // Defaults: a small generic state on no symmetry axis, so that no symmetric
  // solution is picked by accident.
  Eigen::Vector2d v{0.3, 0.1};
  Eigen::Vector2d S{0.05, -0.02};
  Eigen::Vector2d position{0.0, 0.0};
  // For the reduced equations; psi inside (pi/4, 3pi/4), where s > 0 for b < 0.
  double phi = 1.0;
  double psi = 1.3;
  double s = 0.3;
};

struct IntegratorSettings {
  Method method = Method::kDopri5;
  double dt = 1e-4;  // rk4's step, dopri5's first step
  double rtol = 1e-9;
  double atol = 1e-12;
};

struct TimeSettings {
  double transient = 500.0;
  double duration = 100.0;
};

struct RunSpec {
  Equations equations = Equations::kFull;
  model::Parameters parameters;
  InitialState initial;
  IntegratorSettings integrator;
  TimeSettings time;
};

// transient + duration: where a run stops.
inline double endTime(const RunSpec& run) { return run.time.transient + run.time.duration; }

}  // namespace spp::simulation
