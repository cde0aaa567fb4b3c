#include "distributed/wire.h"

#include <cstring>

#include "model/parameter_list.h"

namespace spp::distributed {

// A field added to Classification must travel too, or a worker's rows would
// lose it: this trips on the usual 64-bit Linux layout when the struct grows.
#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(analysis::Classification) == 208,
              "Classification changed: update put() and getClassification()");
#endif

Writer& Writer::u64(std::uint64_t v) {
  char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);
  bytes_.append(b, 8);
  return *this;
}

Writer& Writer::f64(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return u64(bits);
}

Writer& Writer::str(const std::string& s) {
  u64(s.size());
  bytes_ += s;
  return *this;
}

Writer& Writer::optional(const std::optional<double>& v) {
  flag(v.has_value());
  if (v) f64(*v);
  return *this;
}

Writer& Writer::optional(const std::optional<std::string>& v) {
  flag(v.has_value());
  if (v) str(*v);
  return *this;
}

std::uint64_t Reader::u64() {
  if (bytes_.size() - at_ < 8) throw WireError("a message ends early");
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
  at_ += 8;
  return v;
}

double Reader::f64() {
  const std::uint64_t bits = u64();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string Reader::str() {
  const std::uint64_t n = u64();
  if (bytes_.size() - at_ < n) throw WireError("a message ends early");
  std::string s = bytes_.substr(at_, n);
  at_ += n;
  return s;
}

std::optional<double> Reader::optionalDouble() {
  if (!flag()) return std::nullopt;
  return f64();
}

std::optional<std::string> Reader::optionalString() {
  if (!flag()) return std::nullopt;
  return str();
}

void put(Writer& out, const analysis::Classification& c) {
  out.u64(static_cast<std::uint64_t>(c.motion)).flag(c.periodic).flag(c.settled);
  out.optional(c.period).optional(c.omega).optional(c.omega0).optional(c.vMean);
  out.optional(c.sMean).optional(c.eta).optional(c.phi).optional(c.psi);
  out.optional(c.elongation).str(c.reason);
}

analysis::Classification getClassification(Reader& in) {
  analysis::Classification c;
  const std::uint64_t motion = in.u64();
  if (motion > static_cast<std::uint64_t>(analysis::Motion::kUnclassified))
    throw WireError("a motion out of range");
  c.motion = static_cast<analysis::Motion>(motion);
  c.periodic = in.flag();
  c.settled = in.flag();
  c.period = in.optionalDouble();
  c.omega = in.optionalDouble();
  c.omega0 = in.optionalDouble();
  c.vMean = in.optionalDouble();
  c.sMean = in.optionalDouble();
  c.eta = in.optionalDouble();
  c.phi = in.optionalDouble();
  c.psi = in.optionalDouble();
  c.elongation = in.optionalString();
  c.reason = in.str();
  return c;
}

void put(Writer& out, const simulation::InitialState& s) {
  out.f64(s.v[0]).f64(s.v[1]).f64(s.S[0]).f64(s.S[1]).f64(s.position[0]).f64(s.position[1]);
  out.f64(s.phi).f64(s.psi).f64(s.s);
}

void put(Writer& out, const simulation::RunSpec& run) {
  out.u64(static_cast<std::uint64_t>(run.equations));
  const model::Parameters& p = run.parameters;
  for (const model::ParameterInfo& info : model::kModelParameters) out.f64(info.of(p));
  put(out, run.initial);
  const simulation::IntegratorSettings& i = run.integrator;
  out.u64(static_cast<std::uint64_t>(i.method)).f64(i.dt).f64(i.rtol).f64(i.atol);
  out.f64(run.time.transient).f64(run.time.duration);
}

std::uint64_t fingerprint(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace spp::distributed
