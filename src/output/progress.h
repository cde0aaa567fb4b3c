#pragma once

#include <chrono>
#include <string>

namespace spp::output {

// A one-line progress report on stderr ("simulate  42%  t = 420 / 1000
// 3.1e+06 steps/s  ETA 12 s"), redrawn at most five times a second, and only
// when stderr is a terminal: logs and pipes stay clean.
class Progress {
 public:
  // --quiet: no progress line at all, terminal or not.
  static void setQuiet(bool quiet);
  static bool quiet();

  Progress(std::string label, double total, std::string unit);
  ~Progress();
  void update(double done);
  void setTotal(double total) { total_ = total; }
  void finish();

 private:
  std::string label_;
  double total_;
  std::string unit_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace spp::output
