#include "pipeline/special_points_file.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "scene/input_error.h"

namespace spp::pipeline {
namespace {

// Just enough JSON for the file `--points` writes: objects, arrays,
// strings, numbers, null, true and false.
struct Json {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
  double number = 0.0;
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> fields;

  const Json* field(const std::string& key) const {
    for (const auto& [k, v] : fields) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}
  bool parse(Json& out) {
    if (!value(out)) return false;
    space();
    return i_ == s_.size();
  }

 private:
  void space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    space();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  bool word(const char* w, Json& out, Json::Kind kind, bool truth) {
    const std::string_view v(w);
    if (s_.compare(i_, v.size(), v) != 0) return false;
    i_ += v.size();
    out.kind = kind;
    out.number = truth ? 1.0 : 0.0;
    return true;
  }
  bool string(std::string& out) {
    if (!eat('"')) return false;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) ++i_;  // names and types are plain ASCII
      out += s_[i_++];
    }
    return eat('"');
  }
  bool value(Json& out) {
    space();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      out.kind = Json::Kind::kObject;
      if (eat('}')) return true;
      do {
        std::string key;
        Json v;
        if (!string(key) || !eat(':') || !value(v)) return false;
        out.fields.emplace_back(std::move(key), std::move(v));
      } while (eat(','));
      return eat('}');
    }
    if (c == '[') {
      ++i_;
      out.kind = Json::Kind::kArray;
      if (eat(']')) return true;
      do {
        Json v;
        if (!value(v)) return false;
        out.items.push_back(std::move(v));
      } while (eat(','));
      return eat(']');
    }
    if (c == '"') {
      out.kind = Json::Kind::kString;
      return string(out.text);
    }
    if (c == 'n') return word("null", out, Json::Kind::kNull, false);
    if (c == 't') return word("true", out, Json::Kind::kBool, true);
    if (c == 'f') return word("false", out, Json::Kind::kBool, false);
    char* end = nullptr;
    out.kind = Json::Kind::kNumber;
    out.number = std::strtod(s_.c_str() + i_, &end);
    if (end == s_.c_str() + i_) return false;
    i_ = static_cast<std::size_t>(end - s_.c_str());
    return true;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

StoredSpecialPoint readSpecialPoint(const std::string& spec, const char* origin) {
  auto fail = [&](const std::string& why) { throw scene::InputError({.origin = origin}, "", why); };
  const std::size_t hash = spec.rfind('#');
  if (hash == std::string::npos || hash + 1 == spec.size()) {
    fail("expected POINTS.json#ID (a file of --points and a point's id), got \"" + spec + "\"");
  }
  const std::string path = spec.substr(0, hash), idText = spec.substr(hash + 1);
  char* end = nullptr;
  const long id = std::strtol(idText.c_str(), &end, 10);
  if (*end != '\0' || id < 1)
    fail("expected a point's id (1, 2, ...) after '#', got \"" + idText + "\"");
  std::ifstream in(path);
  if (!in) fail("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  Json list;
  if (!Parser(text.str()).parse(list) || list.kind != Json::Kind::kArray) {
    fail(path + " is not a list of special points (a file of spp continue --points)");
  }
  for (const Json& p : list.items) {
    const Json* pid = p.field("id");
    if (!pid || pid->kind != Json::Kind::kNumber || pid->number != static_cast<double>(id))
      continue;
    const Json *type = p.field("type"), *param = p.field("param"), *value = p.field("value"),
               *state = p.field("state");
    if (!type || !param || !value || !state || state->kind != Json::Kind::kArray ||
        (state->items.size() != 4 && state->items.size() != 2) ||
        value->kind != Json::Kind::kNumber) {
      fail(path + "#" + idText +
           " lacks its type, param, value or state ([v1, v2, S11, S12] or [phi, psi])");
    }
    StoredSpecialPoint out;
    out.id = static_cast<int>(id);
    out.type = type->text;
    out.param = param->text;
    out.value = value->number;
    if (const Json* period = p.field("period"); period && period->kind == Json::Kind::kNumber)
      out.period = period->number;
    out.state.resize(static_cast<Eigen::Index>(state->items.size()));
    for (Eigen::Index i = 0; i < out.state.size(); ++i)
      out.state[i] = state->items[static_cast<std::size_t>(i)].number;
    return out;
  }
  fail(path + " has no point of id " + idText + " (" + std::to_string(list.items.size()) +
       " there)");
  return {};
}

}  // namespace spp::pipeline
