// The bad-input corpus (tests/bad_input/): every scene, sweep and command
// line there must be refused with exit code 2, exactly the error line it
// states, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(SPP_SOURCE_DIR) / "tests" / "bad_input";
const std::string kScene = std::string(SPP_SOURCE_DIR) + "/scenes/gravity/zigzag1.toml";
const std::string kSweep = std::string(SPP_SOURCE_DIR) + "/tests/golden/sweeps/scan_coarse.toml";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

struct Case {
  std::string name;
  std::string args;      // with FILE, DIR, OUT, SCENE, SWEEP to fill in
  std::string expected;  // the one error line, with the same names
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// A file's expectation: its first line "# expect: ...", or NAME.expect beside it.
std::string expectationOf(const fs::path& file) {
  const fs::path side = file.string() + ".expect";
  std::ifstream in(fs::exists(side) ? side : file);
  std::string line;
  std::getline(in, line);
  const std::string tag = "# expect: ";
  return line.starts_with(tag) ? line.substr(tag.size()) : line;
}

std::vector<Case> filesIn(const std::string& folder, const std::string& command) {
  std::vector<Case> cases;
  for (const auto& e : fs::directory_iterator(kCorpus / folder)) {
    if (e.path().extension() != ".toml") continue;
    cases.push_back(
        {folder + "_" + e.path().stem().string(),
         command + " FILE -o OUT/result" + (folder == "sweeps" ? ".png --table OUT/t.csv" : ""),
         expectationOf(e.path())});
    cases.back().args = replaced(cases.back().args, "FILE", e.path().string());
    cases.back().expected = replaced(cases.back().expected, "FILE", e.path().string());
  }
  std::sort(cases.begin(), cases.end(),
            [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

std::vector<Case> commandLines() {
  std::vector<Case> cases;
  std::ifstream in(kCorpus / "options.txt");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t arrow = line.find(" ==> ");
    cases.push_back(
        {"options_line_" + std::to_string(n), line.substr(0, arrow), line.substr(arrow + 5)});
  }
  return cases;
}

std::vector<Case> allCases() {
  std::vector<Case> cases = filesIn("scenes", "render");
  for (const Case& c : filesIn("sweeps", "diagram")) cases.push_back(c);
  for (const Case& c : commandLines()) cases.push_back(c);
  return cases;
}

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, IsRefusedWithItsErrorLineAndWritesNothing) {
  TempDir out;
  auto fill = [&](std::string s) {
    s = replaced(s, "OUT", out.path().string());
    s = replaced(s, "SCENE", kScene);
    s = replaced(s, "SWEEP", kSweep);
    return replaced(s, "DIR", kCorpus.string());
  };
  const ProgramResult r = runSpp(fill(GetParam().args));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err, fill(GetParam().expected) + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(fs::is_empty(out.path())) << "nothing written";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(allCases()),
                         [](const testing::TestParamInfo<Case>& p) {
                           std::string name = p.param.name;
                           for (char& c : name)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(BadInputCorpus, CoversScenesSweepsAndCommandLines) {
  EXPECT_GE(filesIn("scenes", "render").size(), 80u);
  EXPECT_GE(filesIn("sweeps", "diagram").size(), 20u);
  EXPECT_GE(commandLines().size(), 20u);
}

}  // namespace
}  // namespace spp::test
