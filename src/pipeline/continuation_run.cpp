#include "pipeline/continuation_run.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "output/atomic_file.h"
#include "output/csv_format.h"
#include "output/json_writer.h"
#include "pipeline/classify_run.h"
#include "scene/input_error.h"

namespace spp::pipeline {
namespace {

using analysis::Motion;

// |v| below this on a branch: the motionless state (the straight motions'
// speeds are of order sqrt(gamma)).
constexpr double kStillSpeed = 1e-9;

const char* motionOf(const analysis::EquilibriumPoint& p) {
  return p.state.head<2>().norm() < kStillSpeed ? "motionless" : "straight";
}

std::string number(double x) { return output::JsonObject::number(x); }

// The period of the orbit a Hopf point gives birth to: 2 pi over its pair's
// frequency.
double hopfPeriod(const analysis::EquilibriumPoint& p) {
  return 2.0 * M_PI / p.eigenvalues.imag().cwiseAbs().maxCoeff();
}

}  // namespace

ContinuationResult continueAttractor(const scene::Scene& scene,
                                     const model::ParameterInfo& parameter, double to) {
  if (scene.run.equations != simulation::Equations::kFull) {
    throw scene::InputError(scene.where("model.equations"), "model.equations",
                            "continuation follows the full equations' equilibria; this scene "
                            "uses the reduced ones");
  }
  ContinuationResult result;
  result.parameter = &parameter;
  simulation::InitialState end;
  result.attractor = classifyRun(scene.run, kClassifyTimeLimit, &end);
  const Motion m = result.attractor.motion;
  if (m != Motion::kStraight && m != Motion::kMotionless) {
    throw scene::InputError(
        scene.where("initial"), "initial",
        "the attractor from this state is " + std::string(analysis::toString(m)) +
            (result.attractor.periodic ? ", a periodic orbit" : "") +
            ": spp continue follows equilibria (straight motions, the motionless state); "
            "periodic orbits are not followed yet");
  }
  model::FullModel::Core start;
  start << end.v[0], end.v[1], end.S[0], end.S[1];
  try {
    result.branch = analysis::continueEquilibrium(scene.run.parameters, parameter, start,
                                                  {.to = to});
  } catch (const std::invalid_argument& e) {
    throw scene::InputError(scene.where("model"), "model",
                            std::string("the attractor cannot be followed: ") + e.what());
  }
  return result;
}

void writeContinuationTable(const ContinuationResult& result, const std::string& path) {
  output::AtomicFile file(path);
  std::FILE* out = file.handle();
  std::fputs(
      "parameter,branch,stable,motion,period,v_mean,s_mean,omega_over_omega0,eta,"
      "leading_eigenvalue,largest_multiplier\n",
      out);
  for (const analysis::EquilibriumPoint& p : result.branch.points) {
    const double speed = p.state.head<2>().norm();
    // S = s (n n - I/2): |(S11, S12)| = s / 2.
    const double s = 2.0 * p.state.tail<2>().norm();
    std::fprintf(out, "%s,0,%s,%s,,%s,%s,,,%s,\n", output::csvNumber(p.param).c_str(),
                 p.stable ? "true" : "false", motionOf(p), output::csvNumber(speed).c_str(),
                 output::csvNumber(s).c_str(),
                 output::csvNumber(p.eigenvalues.real().maxCoeff()).c_str());
  }
  file.commit();
}

void writeSpecialPoints(const ContinuationResult& result, const std::string& path) {
  std::string list = "[";
  int id = 0;
  for (const analysis::SpecialPoint& s : result.branch.special) {
    std::string eigenvalues = "[";
    for (int i = 0; i < 4; ++i) {
      eigenvalues += (i ? ", " : "") + std::string("[") + number(s.at.eigenvalues[i].real()) +
                     ", " + number(s.at.eigenvalues[i].imag()) + "]";
    }
    eigenvalues += "]";
    output::JsonObject o;
    o.field("id", ++id)
        .field("type", analysis::toString(s.type))
        .field("param", "model." + std::string(result.parameter->key))
        .field("value", s.at.param)
        .raw("period", s.type == analysis::SpecialType::kHopf ? number(hopfPeriod(s.at)) : "null")
        .raw("eigenvalues", eigenvalues)
        .raw("state", "[" + number(s.at.state[0]) + ", " + number(s.at.state[1]) + ", " +
                          number(s.at.state[2]) + ", " + number(s.at.state[3]) + "]");
    list += (id > 1 ? ",\n " : "") + o.str();
  }
  list += "]\n";
  output::AtomicFile file(path);
  std::fwrite(list.data(), 1, list.size(), file.handle());
  file.commit();
}

}  // namespace spp::pipeline
