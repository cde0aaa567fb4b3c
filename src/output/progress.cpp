#include "output/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace spp::output {

namespace {
bool g_quiet = false;
}  // namespace

void Progress::setQuiet(bool quiet) { g_quiet = quiet; }
bool Progress::quiet() { return g_quiet; }

Progress::Progress(std::string label, double total, std::string unit)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      enabled_(!g_quiet && ::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ > 0.0 ? std::min(1.0, done / total_) : 1.0;
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s %3.0f%%  %s = %.6g / %.6g  %.3g %s/s  ETA %.0f s\x1b[K",
               label_.c_str(), 100.0 * fraction, unit_.c_str(), done, total_, rate, unit_.c_str(),
               std::ceil(eta));
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_) std::fputs("\r\x1b[K", stderr);
  drawn_ = false;
}

}  // namespace spp::output
