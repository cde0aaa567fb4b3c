#pragma once

namespace spp::cli {

// Parses the command line, runs one command and maps every failure to the exit
// codes of docs/commands.md: 0 success, 2 invalid input, 3 numerical failure, 1 other
// (I/O). Each error is one line on stderr.
int runApp(int argc, char** argv);

}  // namespace spp::cli
