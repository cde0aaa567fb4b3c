#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/parameter_list.h"

// The docs' key tables for [model] are the parameter list's, row for row: a
// number added to model/parameter_list.h (or a force to kForces) fails here
// until docs/scene-format.md, docs/sweep-format.md and docs/outputs.md say it,
// and the message gives the lines to paste.
namespace spp::model {
namespace {

std::string readDoc(const std::string& name) {
  std::ifstream in(std::filesystem::path(SPP_SOURCE_DIR) / "docs" / name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Numbers as the docs print them: a true minus, a point on whole numbers.
std::string shown(double x) {
  char text[32];
  std::snprintf(text, sizeof text, x == std::round(x) ? "%.1f" : "%g", std::abs(x));
  return (x < 0 ? "\u2212" : "") + std::string(text);
}
std::string shownBound(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::abs(x));
  return (x < 0 ? "\u2212" : "") + std::string(text);
}

std::string sceneFormatRow(const ParameterInfo& p) {
  const std::string range = std::string(p.range.loOpen ? "(" : "[") + shownBound(p.range.lo) +
                            ", " + shownBound(p.range.hi) + "]";
  std::string meaning(p.doc);
  if (p.range.loWhy) {
    meaning += " Must be " + std::string(p.range.loOpen ? "> " : ">= ") + shownBound(p.range.lo) +
               ": \"" + p.range.loWhy + "\".";
  }
  return "| `" + std::string(p.key) + "` | number | " +
         (p.required ? std::string("required") : shown(p.fallback())) + " | " + range + " | " +
         meaning + " |";
}

template <class Row>
std::string every(Row row, const char* separator) {
  std::string out;
  for (const ParameterInfo& p : kModelParameters) out += (out.empty() ? "" : separator) + row(p);
  return out;
}

TEST(ParameterDocs, SceneFormatListsEveryNumberOfTheModel) {
  const std::string doc = readDoc("scene-format.md");
  for (const ParameterInfo& p : kModelParameters) {
    EXPECT_NE(doc.find("\n" + sceneFormatRow(p) + "\n"), std::string::npos)
        << "docs/scene-format.md, [model], needs the row\n" << sceneFormatRow(p);
  }
  std::string required;
  for (const ParameterInfo& p : kModelParameters) {
    if (p.required) required += (required.empty() ? "" : " or ") + ("`model." + std::string(p.key) + "`");
  }
  const std::string missing = "- a missing `[model]`, " + required + ";";
  EXPECT_NE(doc.find(missing), std::string::npos) << "docs/scene-format.md needs\n" << missing;
}

TEST(ParameterDocs, SweepFormatListsEveryAxis) {
  const std::string cell =
      "| `key` | string | " +
      every([](const ParameterInfo& p) { return "`\"model." + std::string(p.key) + "\"`"; }, ", ") +
      " |";
  EXPECT_NE(readDoc("sweep-format.md").find(cell), std::string::npos)
      << "docs/sweep-format.md, the axis table, needs\n" << cell;
}

TEST(ParameterDocs, OutputsListsEveryParameterOfRunJson) {
  const std::string row =
      "| `parameters` | object | " +
      every([](const ParameterInfo& p) { return "`" + std::string(p.key) + "`"; }, ", ") + " |";
  EXPECT_NE(readDoc("outputs.md").find(row), std::string::npos)
      << "docs/outputs.md, run.json, needs\n" << row;
}

// The list itself: one entry a key, each with its symbol, range and doc, and
// the defaults of Parameters{} inside their ranges.
TEST(ParameterList, EveryNumberOnceWithItsDescription) {
  for (std::size_t i = 0; i < kModelParameters.size(); ++i) {
    const ParameterInfo& p = kModelParameters[i];
    EXPECT_FALSE(p.key.empty());
    EXPECT_FALSE(p.symbol.empty()) << p.key;
    EXPECT_FALSE(p.doc.empty()) << p.key;
    EXPECT_NE(p.member, nullptr) << p.key;
    EXPECT_TRUE(p.range.contains(p.fallback()) || p.required) << p.key;
    EXPECT_EQ(findParameter(p.key), &p) << p.key;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_NE(kModelParameters[j].key, p.key);
      EXPECT_NE(kModelParameters[j].member, p.member) << p.key;
    }
  }
  // Every force's strength is in the list.
  for (const ForceField* f : kForces) EXPECT_NE(findParameter(f->key()), nullptr) << f->key();
  EXPECT_EQ(kModelParameters.size(), kCoefficients.size() + kForces.size());
  EXPECT_EQ(findParameter("model.gamma"), nullptr);
}

}  // namespace
}  // namespace spp::model
