#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "analysis/motion_classifier.h"
#include "simulation/run_spec.h"

// What the ranks of a job send each other, as bytes: the results of runs
// that rank 0 writes as if it had run them itself, so every double travels
// as its bits (a table row must not depend on which rank made it).
namespace spp::distributed {

// A message that does not read back: a bug or ranks of different builds.
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Writer {
 public:
  Writer& u64(std::uint64_t v);
  Writer& i64(std::int64_t v) { return u64(static_cast<std::uint64_t>(v)); }
  Writer& f64(double v);
  Writer& flag(bool v) { return u64(v ? 1 : 0); }
  Writer& str(const std::string& s);
  Writer& optional(const std::optional<double>& v);
  Writer& optional(const std::optional<std::string>& v);
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  std::uint64_t u64();
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64();
  bool flag() { return u64() != 0; }
  std::string str();
  std::optional<double> optionalDouble();
  std::optional<std::string> optionalString();
  bool done() const { return at_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

void put(Writer& out, const analysis::Classification& c);
analysis::Classification getClassification(Reader& in);

// Every field of a run, for fingerprints: ranks that read different files
// (a node with another copy of the sweep) are refused rather than mixed.
void put(Writer& out, const simulation::RunSpec& run);
void put(Writer& out, const simulation::InitialState& s);

// FNV-1a over bytes.
std::uint64_t fingerprint(const std::string& bytes);

}  // namespace spp::distributed
