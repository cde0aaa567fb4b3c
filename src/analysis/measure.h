#pragma once

#include <optional>

#include "analysis/motion_classifier.h"
#include "util/enum_names.h"

namespace spp::analysis {

// A quantity of a classified motion that a scan draws against its parameter.
enum class Measure { kOmegaRatio, kEta, kVMean, kSMean, kPeriod };
inline constexpr util::NameTable<Measure, 5> kMeasureNames{{
    {"omega_over_omega0", Measure::kOmegaRatio},
    {"eta", Measure::kEta},
    {"v_mean", Measure::kVMean},
    {"s_mean", Measure::kSMean},
    {"period", Measure::kPeriod},
}};

// The measure of a classification; nullopt where it does not apply.
inline std::optional<double> measureOf(const Classification& c, Measure m) {
  switch (m) {
    case Measure::kOmegaRatio:
      return c.omegaRatio();
    case Measure::kEta:
      return c.eta;
    case Measure::kVMean:
      return c.vMean;
    case Measure::kSMean:
      return c.sMean;
    case Measure::kPeriod:
      return c.period;
  }
  return std::nullopt;
}

}  // namespace spp::analysis
