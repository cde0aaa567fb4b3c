#pragma once

// The yardstick: the same RK4 arithmetic on the full model as a plain scalar C
// loop, six doubles in locals, no Eigen, no checks, no sampling. Inline, so
// that the benchmark compiles it in the same translation unit as spp's step
// (with the same flags, -ffp-contract=off included): what is compared is the
// arithmetic, not a call across object files that only one side pays.
struct PlainState {
  double x, y, v1, v2, s11, s12;
};
struct PlainParams {
  double gamma, kappa, a, b, g, h;
};

inline void plainRhs(const PlainParams& p, const PlainState& y, PlainState& d) {
  const double speed2 = y.v1 * y.v1 + y.v2 * y.v2;
  const double growth = p.gamma - speed2;
  d.x = y.v1;
  d.y = y.v2;
  d.v1 = growth * y.v1 - p.a * (y.s11 * y.v1 + y.s12 * y.v2);
  d.v2 = growth * y.v2 - p.a * (y.s12 * y.v1 - y.s11 * y.v2) - p.g;
  d.s11 = -p.kappa * y.s11 + 0.5 * p.b * (y.v1 * y.v1 - y.v2 * y.v2) + 0.5 * p.h;
  d.s12 = -p.kappa * y.s12 + p.b * y.v1 * y.v2;
}

inline PlainState plainAxpy(const PlainState& y, double h, const PlainState& k) {
  return {y.x + h * k.x,   y.y + h * k.y,     y.v1 + h * k.v1,
          y.v2 + h * k.v2, y.s11 + h * k.s11, y.s12 + h * k.s12};
}

inline PlainState plainRk4(PlainState s, const PlainParams& p, double dt, long steps) {
  PlainState k1, k2, k3, k4;
  for (long i = 0; i < steps; ++i) {
    plainRhs(p, s, k1);
    plainRhs(p, plainAxpy(s, 0.5 * dt, k1), k2);
    plainRhs(p, plainAxpy(s, 0.5 * dt, k2), k3);
    plainRhs(p, plainAxpy(s, dt, k3), k4);
    const double w = dt / 6.0;
    s.x += w * (k1.x + 2.0 * (k2.x + k3.x) + k4.x);
    s.y += w * (k1.y + 2.0 * (k2.y + k3.y) + k4.y);
    s.v1 += w * (k1.v1 + 2.0 * (k2.v1 + k3.v1) + k4.v1);
    s.v2 += w * (k1.v2 + 2.0 * (k2.v2 + k3.v2) + k4.v2);
    s.s11 += w * (k1.s11 + 2.0 * (k2.s11 + k3.s11) + k4.s11);
    s.s12 += w * (k1.s12 + 2.0 * (k2.s12 + k3.s12) + k4.s12);
  }
  return s;
}
