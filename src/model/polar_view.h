#pragma once

namespace spp::model {

// The polar variables of the paper, derived from the tensor state:
// v = v (cos phi, sin phi), S = s (n n - I/2), n = (cos theta, sin theta),
// psi = theta - phi. Ranges (docs/outputs.md): phi in [0, 2 pi), theta and psi in [0, pi).
struct PolarState {
  double v = 0.0;
  double phi = 0.0;
  double s = 0.0;
  double theta = 0.0;
  double psi = 0.0;
};

// Where v or s is exactly 0 its angle is undefined; the outputs give the last
// non-zero value, so the view remembers the angles it has seen.
class PolarView {
 public:
  PolarState operator()(double v1, double v2, double s11, double s12);

 private:
  double phi_ = 0.0;
  double theta_ = 0.0;
};

// The tensor components of a polar state (the inverse map).
struct TensorComponents {
  double v1, v2, s11, s12;
};
TensorComponents toTensor(double v, double phi, double s, double theta);

}  // namespace spp::model
