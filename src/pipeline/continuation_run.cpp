#include "pipeline/continuation_run.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "model/parameter_list.h"
#include "model/reduced_model.h"
#include "output/atomic_file.h"
#include "output/csv_format.h"
#include "output/json_writer.h"
#include "pipeline/classify_run.h"
#include "scene/edit_distance.h"
#include "scene/input_error.h"
#include "util/warn.h"

namespace spp::pipeline {
namespace {

using analysis::Motion;

// |v| below this on a branch: the motionless state (the straight motions'
// speeds are of order sqrt(gamma)).
constexpr double kStillSpeed = 1e-9;

const char* motionOf(const analysis::EquilibriumPoint& p) {
  return p.speed < kStillSpeed ? "motionless" : "straight";
}

std::string number(double x) { return output::JsonObject::number(x); }
std::string csv(double x) { return std::isfinite(x) ? output::csvNumber(x) : ""; }

std::string complexList(const auto& values) {
  std::string out = "[";
  for (int i = 0; i < values.size(); ++i) {
    out += (i ? ", " : "") + std::string("[") + number(values[i].real()) + ", " +
           number(values[i].imag()) + "]";
  }
  return out + "]";
}

std::string stateList(const Eigen::VectorXd& c) {
  std::string out = "[";
  for (int i = 0; i < c.size(); ++i) out += (i ? ", " : "") + number(c[i]);
  return out + "]";
}

bool isReduced(const scene::Scene& scene) {
  return scene.run.equations == simulation::Equations::kReduced;
}

// Continuation follows the full and the two-variable reduced equations; the
// three-variable ones are refused.
void checkEquations(const scene::Scene& scene) {
  if (scene.run.equations == simulation::Equations::kReducedS) {
    throw scene::InputError(scene.where("model.equations"), "model.equations",
                            "continuation follows \"full\" and \"reduced\"; this scene uses "
                            "\"reduced-s\"");
  }
}

// The period of the orbit a Hopf point gives birth to: 2 pi over its pair's
// frequency.
double hopfPeriod(const analysis::EquilibriumPoint& p) {
  return 2.0 * M_PI / p.eigenvalues.imag().cwiseAbs().maxCoeff();
}

std::string line(std::string_view type, const model::ParameterInfo& parameter, double value) {
  char text[96];
  std::snprintf(text, sizeof text, "%s model.%s = %.12g", std::string(type).c_str(),
                std::string(parameter.key).c_str(), value);
  return text;
}

// The first orbit's size off a Hopf point, in (v, S): small enough that it
// is the normal form's circle (the parameter off by its square, 1e-6), large
// enough that shooting tells it from the equilibrium.
constexpr double kHopfAmplitude = 1e-3;
// The doubled orbit's first offset from the orbit that doubles, and the
// other branch's at a branch point of cycles: as small for the same reasons.
constexpr double kDoublingAmplitude = 1e-3;

}  // namespace

std::vector<std::string> ContinuationResult::specialLines() const {
  std::vector<std::string> out;
  if (equilibria) {
    for (const analysis::SpecialPoint& s : equilibria->special)
      out.push_back(line(analysis::toString(s.type), *parameter, s.at.param));
  } else {
    for (const analysis::OrbitSpecialPoint& s : orbits->special)
      out.push_back(line(analysis::toString(s.type), *parameter, s.at.param));
  }
  return out;
}

const model::ParameterInfo& continuationParameter(const std::string& key, const char* origin) {
  std::string names, hint;
  for (const model::ParameterInfo& p : model::kModelParameters) {
    const std::string name = "model." + std::string(p.key);
    if (name == key) return p;
    names += (names.empty() ? "" : ", ") + name;
    if (scene::editDistance(name, key) <= 2) hint = "; did you mean \"" + name + "\"?";
  }
  throw scene::InputError({.origin = origin}, "",
                          "expected one of " + names + ", got \"" + key + "\"" + hint);
}

FoundAttractor findAttractor(const scene::Scene& scene) {
  checkEquations(scene);
  FoundAttractor found;
  found.classification = classifyRun(scene.run, kClassifyTimeLimit, &found.end);
  return found;
}

ContinuationResult continueAttractor(const scene::Scene& scene,
                                     const model::ParameterInfo& parameter, double to) {
  return continueAttractor(scene, findAttractor(scene), parameter, to);
}

ContinuationResult continueAttractor(const scene::Scene& scene, const FoundAttractor& found,
                                     const model::ParameterInfo& parameter, double to,
                                     std::string_view stopAt) {
  ContinuationResult result;
  result.parameter = &parameter;
  result.attractor = found.classification;
  const simulation::InitialState& end = found.end;
  const analysis::Classification& c = result.attractor;
  model::FullModel::Core start;
  start << end.v[0], end.v[1], end.S[0], end.S[1];
  const Eigen::Vector2d angles(end.phi, end.psi);
  const bool reduced = isReduced(scene);
  const analysis::ContinuationSettings settings{.to = to, .stopAt = stopAt};
  const model::Parameters& base = scene.run.parameters;
  try {
    if (c.motion == Motion::kStraight || c.motion == Motion::kMotionless) {
      result.equilibria =
          reduced ? analysis::continueReducedEquilibrium(base, parameter, angles, settings)
                  : analysis::continueEquilibrium(base, parameter, start, settings);
    } else if (c.periodic && c.period) {
      result.orbits =
          reduced ? analysis::continueReducedOrbit(base, parameter, angles, *c.period, settings)
                  : analysis::continueOrbit(base, parameter, start, *c.period, settings);
    } else {
      throw scene::InputError(scene.where("initial"), "initial",
                              "the attractor from this state is " +
                                  std::string(analysis::toString(c.motion)) +
                                  ", neither an equilibrium nor a periodic orbit: nothing to "
                                  "follow (" +
                                  c.reason + ")");
    }
  } catch (const std::invalid_argument& e) {
    throw scene::InputError(scene.where("model"), "model",
                            "the attractor (" + std::string(analysis::toString(c.motion)) +
                                ") cannot be followed: " + e.what());
  }
  return result;
}

ContinuationResult continueFromPoint(const scene::Scene& scene,
                                     const model::ParameterInfo& parameter, double to,
                                     const StoredSpecialPoint& start) {
  const std::string key = "model." + std::string(parameter.key);
  const std::string where = "point " + std::to_string(start.id);
  if (start.param != key) {
    throw scene::InputError({.origin = "--start"}, "",
                            where + " is of " + start.param + ", not of --param " + key);
  }
  // A branch point with a period is one of cycles: the other branch there is
  // of orbits too.
  const bool fromCycles = start.type == "branch-point" && start.period > 0.0;
  const bool fromOrbit = start.type == "period-doubling" || fromCycles;
  if (start.type != "hopf" && start.type != "branch-point" && !fromOrbit) {
    throw scene::InputError({.origin = "--start"}, "",
                            where + " is a " + start.type +
                                " point; a branch is started from a hopf, branch-point or "
                                "period-doubling point");
  }
  checkEquations(scene);
  model::Parameters at = scene.run.parameters;
  parameter.of(at) = start.value;
  const bool reduced = isReduced(scene);
  // The reduced equations' flow is in the plane: an orbit's one nontrivial
  // multiplier is positive, and none doubles its period.
  if (reduced && start.type == "period-doubling") {
    throw scene::InputError({.origin = "--start"}, "",
                            where +
                                " is a period-doubling point; this scene uses the reduced "
                                "equations, whose orbits do not double");
  }
  if (reduced && fromCycles) {
    throw scene::InputError({.origin = "--start"}, "",
                            where +
                                " is a branch point of cycles; the other branch there is started "
                                "in the full equations (this scene uses the reduced ones)");
  }
  const Eigen::Index size = reduced ? 2 : 4;
  // A Hopf or branch point of the scene's equations, to the file's 12 digits.
  const double residual = start.state.size() != size ? INFINITY
                          : fromOrbit                ? 0.0
                          : reduced
                              ? model::ReducedModel(at).flow(start.state[0], start.state[1]).norm()
                              : model::FullModel(at).coreDerivative(start.state).norm();
  if (residual > 1e-8) {
    throw scene::InputError({.origin = "--start"}, "",
                            where + " is no equilibrium of this scene's equations at " + key +
                                " = " + number(start.value) +
                                " (its other numbers differ from the run that found it?)");
  }
  ContinuationResult result;
  result.parameter = &parameter;
  const analysis::ContinuationSettings settings{.to = to};
  try {
    const model::Parameters& base = scene.run.parameters;
    if (start.type == "branch-point" && !fromCycles) {
      result.equilibria = reduced
                              ? analysis::continueReducedFromBranchPoint(
                                    base, parameter, start.state.head<2>(), start.value, settings)
                              : analysis::continueFromBranchPoint(base, parameter, start.state,
                                                                  start.value, settings);
      result.attractor.motion = result.equilibria->points.front().speed < kStillSpeed
                                    ? Motion::kMotionless
                                    : Motion::kStraight;
      return result;
    }
    const analysis::OrbitGuess guess =
        fromCycles ? analysis::orbitNearCycleBranchPoint(base, parameter, start.state, start.period,
                                                         start.value, kDoublingAmplitude)
        : fromOrbit ? analysis::orbitNearPeriodDoubling(base, parameter, start.state, start.period,
                                                        start.value, kDoublingAmplitude)
        : reduced
            ? analysis::reducedOrbitNearHopf(base, parameter, start.state.head<2>(), start.value,
                                             kHopfAmplitude)
            : analysis::orbitNearHopf(base, parameter, start.state, start.value, kHopfAmplitude);
    parameter.of(at) = guess.param;
    result.orbits =
        reduced ? analysis::continueReducedOrbit(at, parameter, guess.state, guess.period, settings)
                : analysis::continueOrbit(at, parameter, guess.state, guess.period, settings);
  } catch (const std::invalid_argument& e) {
    throw scene::InputError({.origin = "--start"}, "",
                            "no orbit from " + where + ": " + std::string(e.what()));
  }
  result.attractor = result.orbits->points.front().motion;
  return result;
}

void refuseReducedLines(const scene::Scene& scene) {
  if (isReduced(scene)) {
    throw scene::InputError({.origin = "--param2"}, "",
                            "follows special points of the full equations in two parameters; "
                            "this scene uses the reduced ones");
  }
}

std::vector<analysis::HopfLine> hopfLines(const scene::Scene& scene,
                                          const ContinuationResult& result,
                                          const model::ParameterInfo& param2,
                                          const analysis::ContinuationSettings& along) {
  if (&param2 == result.parameter) {
    throw scene::InputError({.origin = "--param2"}, "", "must differ from --param");
  }
  refuseReducedLines(scene);
  std::vector<analysis::HopfLine> lines;
  if (!result.equilibria) return lines;  // a branch of orbits: specialPointLines
  for (const analysis::SpecialPoint& s : result.equilibria->special) {
    if (s.type != analysis::SpecialType::kHopf) continue;
    try {
      lines.push_back(analysis::continueHopfLine(scene.run.parameters, *result.parameter, param2,
                                                 s.at.state, s.at.param, along));
    } catch (const std::invalid_argument& e) {
      throw scene::InputError(
          {.origin = "--param2"}, "",
          "the Hopf point at " + number(s.at.param) + " cannot be followed: " + e.what());
    }
  }
  return lines;
}

std::string pointWords(std::string_view type) {
  return type == "branch-point" ? "branch point" : std::string(type) + " point";
}

std::vector<analysis::SpecialLine> specialPointLines(const scene::Scene& scene,
                                                     const ContinuationResult& result,
                                                     const model::ParameterInfo& param2,
                                                     const analysis::ContinuationSettings& along) {
  refuseReducedLines(scene);
  std::vector<analysis::SpecialLine> lines;
  const analysis::ContinuationSettings& settings = along;
  const model::Parameters& base = scene.run.parameters;
  auto refuse = [&](std::string_view type, double value, const std::invalid_argument& e) {
    return scene::InputError(
        {.origin = "--param2"}, "",
        "the " + pointWords(type) + " at " + number(value) + " cannot be followed: " + e.what());
  };
  if (result.equilibria) {
    for (const analysis::SpecialPoint& s : result.equilibria->special) {
      if (s.type != analysis::SpecialType::kFold) continue;
      try {
        lines.push_back(analysis::continueFoldLine(base, *result.parameter, param2, s.at.state,
                                                   s.at.param, settings));
      } catch (const std::invalid_argument& e) {
        throw refuse("fold", s.at.param, e);
      }
    }
    return lines;
  }
  // The first orbit's parameters: the scene's, or where --start put the branch.
  model::Parameters at = base;
  result.parameter->of(at) = result.orbits->points.front().param;
  for (const analysis::OrbitSpecialPoint& s : result.orbits->special) {
    // A homoclinic end has no line of its own here (continueOrbitSpecialLine
    // says why).
    if (s.type == analysis::OrbitSpecialType::kHomoclinic) continue;
    try {
      lines.push_back(analysis::continueOrbitSpecialLine(
          at, *result.parameter, param2, s.type, s.at.state, s.at.period, s.at.param, settings));
    } catch (const std::invalid_argument& e) {
      // A branch point of cycles that cannot be followed (an orbit without
      // a mirror symmetry) has no line; the branch's other points still do.
      if (s.type != analysis::OrbitSpecialType::kBranchPoint) {
        throw refuse(analysis::toString(s.type), s.at.param, e);
      }
      util::warn("--param2: the branch point of cycles at " + number(s.at.param) +
                 " has no line: " + e.what());
    }
  }
  return lines;
}

void writeHopfLines(const std::vector<analysis::HopfLine>& lines, const std::string& path,
                    const std::vector<analysis::SpecialLine>& others) {
  output::AtomicFile file(path);
  std::FILE* out = file.handle();
  std::fputs("name,x,y\n", out);
  bool any = false;
  auto row = [&](std::string_view name, double x, double y) {
    std::fprintf(out, "%s,%s,%s\n", std::string(name).c_str(), csv(x).c_str(), csv(y).c_str());
  };
  // A row "NAME,," between two lines.
  auto gap = [&](std::string_view name) {
    if (any) std::fprintf(out, "%s,,\n", std::string(name).c_str());
    any = true;
  };
  for (const analysis::HopfLine& l : lines) {
    gap("hopf");
    for (const analysis::HopfLinePoint& p : l.points) row("hopf", p.param2, p.param);
  }
  for (const analysis::SpecialLine& l : others) {
    gap(l.name);
    for (const analysis::SpecialLinePoint& p : l.points) row(l.name, p.param2, p.param);
  }
  file.commit();
}

double omegaRatio(const analysis::OrbitPoint& p) {
  return p.motion.omega0 ? 2.0 * M_PI / p.period / *p.motion.omega0 : NAN;
}

void writeContinuationHeader(std::FILE* out) {
  std::fputs(
      "parameter,branch,stable,motion,period,v_mean,s_mean,omega_over_omega0,eta,"
      "leading_eigenvalue,largest_multiplier\n",
      out);
}

void writeContinuationRows(std::FILE* out, const ContinuationResult& result, int branch,
                           RowOrder order) {
  auto rows = [&](const auto& points, auto&& row) {
    if (order == RowOrder::kReversed) {
      for (auto p = points.rbegin(); p != points.rend(); ++p) row(*p);
    } else {
      const std::size_t first = order == RowOrder::kAfterTheFirst ? 1 : 0;
      for (std::size_t i = first; i < points.size(); ++i) row(points[i]);
    }
  };
  if (result.equilibria) {
    rows(result.equilibria->points, [&](const analysis::EquilibriumPoint& p) {
      std::fprintf(out, "%s,%d,%s,%s,,%s,%s,,,%s,\n", csv(p.param).c_str(), branch,
                   p.stable ? "true" : "false", motionOf(p), csv(p.speed).c_str(),
                   csv(p.deformation).c_str(), csv(p.eigenvalues.real().maxCoeff()).c_str());
    });
  } else {
    rows(result.orbits->points, [&](const analysis::OrbitPoint& p) {
      const analysis::Classification& m = p.motion;
      const double eta = m.motion == Motion::kCircularDrift && m.eta ? *m.eta : NAN;
      std::fprintf(out, "%s,%d,%s,%s,%s,%s,%s,%s,%s,,%s\n", csv(p.param).c_str(), branch,
                   p.stable ? "true" : "false", std::string(analysis::toString(m.motion)).c_str(),
                   csv(p.period).c_str(), csv(p.vMean).c_str(), csv(p.sMean).c_str(),
                   csv(omegaRatio(p)).c_str(), csv(eta).c_str(),
                   csv(p.largestMultiplier()).c_str());
    });
  }
}

void writeContinuationTable(const ContinuationResult& result, const std::string& path) {
  output::AtomicFile file(path);
  writeContinuationHeader(file.handle());
  writeContinuationRows(file.handle(), result, 0, RowOrder::kAsFollowed);
  file.commit();
}

void appendSpecialPoints(const ContinuationResult& result, std::optional<int> branch, int& id,
                         std::string& list) {
  auto add = [&](std::string_view type, double value, const std::string& period, const char* key,
                 const std::string& values, const Eigen::VectorXd& state) {
    output::JsonObject o;
    o.field("id", ++id);
    if (branch) o.field("branch", *branch);
    o.field("type", type)
        .field("param", "model." + std::string(result.parameter->key))
        .field("value", value)
        .raw("period", period)
        .raw(key, values)
        .raw("state", stateList(state));
    list += (list.empty() ? "" : ",\n ") + o.str();
  };
  if (result.equilibria) {
    for (const analysis::SpecialPoint& s : result.equilibria->special) {
      add(analysis::toString(s.type), s.at.param,
          s.type == analysis::SpecialType::kHopf ? number(hopfPeriod(s.at)) : "null", "eigenvalues",
          complexList(s.at.eigenvalues), s.at.state);
    }
  } else {
    for (const analysis::OrbitSpecialPoint& s : result.orbits->special) {
      add(analysis::toString(s.type), s.at.param, number(s.at.period), "multipliers",
          complexList(s.at.multipliers), s.at.state);
    }
  }
}

void writeSpecialPointList(const std::string& list, const std::string& path) {
  const std::string text = "[" + list + "]\n";
  output::AtomicFile file(path);
  std::fwrite(text.data(), 1, text.size(), file.handle());
  file.commit();
}

void writeSpecialPoints(const ContinuationResult& result, const std::string& path) {
  std::string list;
  int id = 0;
  appendSpecialPoints(result, std::nullopt, id, list);
  writeSpecialPointList(list, path);
}

}  // namespace spp::pipeline
