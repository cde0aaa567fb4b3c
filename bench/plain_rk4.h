#pragma once

// The yardstick: the same RK4 arithmetic on the full model as a plain scalar C
// loop, six doubles in locals, no Eigen, no checks, no sampling.
struct PlainState {
  double x, y, v1, v2, s11, s12;
};
struct PlainParams {
  double gamma, kappa, a, b, g, h;
};
PlainState plainRk4(PlainState s, const PlainParams& p, double dt, long steps);
