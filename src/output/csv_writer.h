#pragma once

#include <cstdio>

#include "simulation/run.h"

namespace spp::output {

// The CSV of `spp simulate` (docs/outputs.md): header
//   t,x,y,v1,v2,S11,S12,v,phi,s,theta,psi
// then one row per sample. Numbers are written in the shortest form that reads
// back to the same double, so that the text is exact and deterministic.
class CsvWriter {
 public:
  explicit CsvWriter(std::FILE* out);
  void header();
  void row(const simulation::Sample& s);
  // Throws IoError if any write failed (a full disk), BrokenPipe when the
  // reader closed the pipe.
  void finish(const char* name);

 private:
  [[noreturn]] static void fail(const char* name);
  std::FILE* out_;
};

}  // namespace spp::output
