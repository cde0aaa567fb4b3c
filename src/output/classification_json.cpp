#include "output/classification_json.h"

#include "output/json_writer.h"

namespace spp::output {

std::string classificationJson(const analysis::Classification& c) {
  // Ten digits: periods are measured to about 1e-6, more would be noise.
  JsonObject json(10);
  json.field("motion", analysis::toString(c.motion))
      .field("periodic", c.periodic)
      .field("period", c.period)
      .field("omega", c.omega)
      .field("omega0", c.omega0)
      .field("omega_over_omega0", c.omegaRatio())
      .field("v_mean", c.vMean)
      .field("s_mean", c.sMean)
      .field("eta", c.eta)
      .field("phi", c.phi)
      .field("psi", c.psi)
      .field("elongation", c.elongation)
      .field("settled", c.settled)
      .field("reason", c.reason.empty() ? std::nullopt : std::optional<std::string>(c.reason));
  return json.str();
}

}  // namespace spp::output
