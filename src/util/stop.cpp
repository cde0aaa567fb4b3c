#include "util/stop.h"

#include <atomic>
#include <csignal>

namespace spp::util {
namespace {

std::atomic<int> g_signal{0};

extern "C" void onStopSignal(int signal) {
  g_signal.store(signal);
  // A second one is not caught: the process ends as it would without spp's help.
  std::signal(signal, SIG_DFL);
}

}  // namespace

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

int stopSignal() { return g_signal.load(std::memory_order_relaxed); }

void requestStop(int signal) { g_signal.store(signal); }

void clearStop() { g_signal.store(0); }

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "signal " + std::to_string(signal);
  }
}

Stopped::Stopped(int signal) : signal_(signal), what_("stopped by " + signalName(signal)) {}

Stopped::Stopped(int signal, const std::string& detail)
    : signal_(signal), what_("stopped by " + signalName(signal) + " " + detail) {}

}  // namespace spp::util
