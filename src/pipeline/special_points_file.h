#pragma once

#include <string>

#include "model/full_model.h"

// Reading back a special point of `spp continue --points FILE.json`, for
// `--start FILE.json#ID`: the branch switched onto there.
namespace spp::pipeline {

struct StoredSpecialPoint {
  int id = 0;
  std::string type;   // "hopf", "branch-point", ...
  std::string param;  // "model.g"
  double value = 0.0;
  double period = 0.0;  // an orbit's; 0 where the file has null
  // [v1, v2, S11, S12], or [phi, psi] from a run of the reduced equations.
  Eigen::VectorXd state;
};

// "FILE.json#ID": that file's point of that id. scene::InputError at
// `origin` (the option) where the form, the file or the point is wrong.
StoredSpecialPoint readSpecialPoint(const std::string& spec, const char* origin);

}  // namespace spp::pipeline
