#pragma once

// spp's exit codes, as docs/commands.md lists them. Every place that ends
// the process or hands a code to another rank names one of these.
namespace spp::util {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;       // an output could not be written, an internal error
inline constexpr int kExitInvalidInput = 2;  // a scene, sweep or option refused: nothing written
inline constexpr int kExitNumerical = 3;     // the integration blew up
// 128 + SIGPIPE: what a shell expects of a program whose reader went away.
inline constexpr int kExitBrokenPipe = 141;

// A signal's conventional exit code: 130 for SIGINT, 143 for SIGTERM.
constexpr int exitCodeOfSignal(int signal) { return 128 + signal; }

}  // namespace spp::util
