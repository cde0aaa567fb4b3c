#pragma once

#include <string>

#include "analysis/motion_classifier.h"

namespace spp::output {

// The JSON object of `spp classify`: every field, null where it does not apply.
std::string classificationJson(const analysis::Classification& c);

}  // namespace spp::output
