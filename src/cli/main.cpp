#include "cli/app.h"

int main(int argc, char** argv) { return spp::cli::runApp(argc, argv); }
