#pragma once

#include <Eigen/Core>

#include "integrate/dopri5.h"
#include "integrate/rk4.h"
#include "integrate/sample_clock.h"

namespace spp::test {

// Keeps the last sample of an integration.
template <class Model>
struct LastSample {
  typename Model::State y;
  double t = 0.0;
  void sample(double time, const typename Model::State& state) {
    t = time;
    y = state;
  }
  void stepped(double) {}
};

template <class Model>
typename Model::State rk4To(const Model& m, const typename Model::State& y0, double tEnd,
                            double dt) {
  LastSample<Model> last;
  integrate::integrateRk4(m, y0, 0.0, dt, integrate::SampleClock(tEnd, 1.0, tEnd), last);
  return last.y;
}

template <class Model>
typename Model::State dopri5To(const Model& m, const typename Model::State& y0, double tEnd,
                               double rtol = 1e-11, double atol = 1e-13) {
  LastSample<Model> last;
  integrate::Dopri5Settings settings{rtol, atol, 1e-4};
  integrate::integrateDopri5(m, y0, 0.0, settings, integrate::SampleClock(tEnd, 1.0, tEnd), last);
  return last.y;
}

}  // namespace spp::test
