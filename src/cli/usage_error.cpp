#include "cli/usage_error.h"

#include <cstdlib>
#include <regex>
#include <vector>

namespace spp::cli {
namespace {

// What an option that failed to convert takes, judged by the value given:
// every numeric option of spp's is a number, some a whole one, some at least 0.
std::string accepted(const std::string& value) {
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size()) return "a number";
  if (x != static_cast<double>(static_cast<long long>(x))) return "a whole number";
  return "a whole number of 0 or more";
}

// "--output" as the user may type it: "-o/--output" where there is a short name.
std::string optionName(const CLI::App* command, const std::string& name) {
  if (command == nullptr) return name;
  const CLI::Option* option = command->get_option_no_throw(name);
  if (option == nullptr || option->get_lnames().empty() || option->get_snames().empty())
    return name;
  return "-" + option->get_snames().front() + "/--" + option->get_lnames().front();
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

std::string usageMessage(const CLI::ParseError& error, const CLI::App& app,
                         const std::string& command) {
  const std::string what = error.what();
  const std::string spp = command.empty() ? "spp" : "spp " + command;
  const CLI::App* sub = nullptr;
  if (!command.empty()) {
    try {
      sub = app.get_subcommand(command);
    } catch (const CLI::OptionNotFound&) {
    }
  }
  const std::string help = " (see " + spp + " --help)";
  std::smatch m;
  std::string line;
  if (std::regex_match(what, m, std::regex("Could not convert: (\\S+) = (.*)")) ||
      std::regex_match(what, m, std::regex("The value (.*) is not an allowed value for (\\S+)"))) {
    const bool nameFirst = what.starts_with("Could");
    const std::string name = nameFirst ? m[1].str() : m[2].str();
    const std::string value = nameFirst ? m[2].str() : m[1].str();
    line =
        optionName(sub, name) + ": error: expected " + accepted(value) + ", got \"" + value + "\"";
  } else if (std::regex_match(what, m, std::regex("(\\S+): too many inputs for a flag")) ||
             std::regex_match(what, m, std::regex("(\\S+): Should be true/false or a number"))) {
    line = m[1].str() + ": error: is a flag and takes no value";
  } else if (std::regex_match(what, m,
                              std::regex("(\\S+): At Most (\\d+) required but received (\\d+)"))) {
    line = optionName(sub, m[1].str()) + ": error: takes " +
           (m[2].str() == "1" ? std::string("one value") : m[2].str() + " values") + ", got " +
           m[3].str() + " (given more than once?)";
  } else if (std::regex_match(what, m,
                              std::regex("Expected (exactly|at least) (\\d+) arguments? to (\\S+), "
                                         "got (\\d+)")) ||
             std::regex_match(what, m, std::regex("(\\S+): (\\d+) required (\\S+) missing"))) {
    const std::string name = m.size() == 5 ? m[3].str() : m[1].str();
    const std::string option = name.starts_with("-") ? name : "--" + name;
    line = optionName(sub, option) + ": error: expects a value after it";
  } else if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    // In the order typed: CLI11 lists them the other way round.
    const std::vector<std::string> extras = sub ? sub->remaining(true) : app.remaining(true);
    line = spp + ": error: " +
           (extras.size() == 1 ? "unexpected argument \"" : "unexpected arguments \"") +
           joined(extras) + "\"";
  } else if (what.starts_with("A subcommand")) {
    std::string commands;
    for (const CLI::App* c : app.get_subcommands({}))
      commands += (commands.empty() ? "" : ", ") + c->get_name();
    line = "spp: error: a command is needed first (" + commands + ")";
  } else if (std::regex_match(what, m, std::regex("(\\S+) is required"))) {
    const std::string name = m[1].str();
    line = spp + ": error: " + (name.starts_with("-") ? optionName(sub, name) : std::string(name)) +
           " is required";
  } else if (std::regex_match(what, m, std::regex("(\\S+) excludes (\\S+)"))) {
    line = m[1].str() + ": error: cannot be given with " + m[2].str();
  } else if (std::regex_match(what, m, std::regex("(\\S+) requires (\\S+)"))) {
    line = m[1].str() + ": error: needs " + m[2].str() + " too";
  } else if (std::regex_match(what, m, std::regex("(-\\S+): (.*)"))) {
    line = m[1].str() + ": error: " + m[2].str();
  } else {
    line = spp + ": error: " + what;
  }
  return line + help;
}

}  // namespace spp::cli
