#include "output/csv_writer.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <string>

#include "output/csv_format.h"
#include "output/io_error.h"

namespace spp::output {

CsvWriter::CsvWriter(std::FILE* out) : out_(out) {}

void CsvWriter::header() { std::fputs("t,x,y,v1,v2,S11,S12,v,phi,s,theta,psi\n", out_); }

void CsvWriter::row(const simulation::Sample& s) {
  const double values[] = {s.t,   s.x,       s.y,         s.v1,      s.v2,          s.s11,
                           s.s12, s.polar.v, s.polar.phi, s.polar.s, s.polar.theta, s.polar.psi};
  char line[12 * 32];
  char* at = line;
  for (std::size_t i = 0; i < std::size(values); ++i) {
    if (i) *at++ = ',';
    at = writeCsvNumber(at, line + sizeof line, values[i]);
  }
  *at++ = '\n';
  const auto length = static_cast<std::size_t>(at - line);
  if (std::fwrite(line, 1, length, out_) != length) fail("the CSV");
}

void CsvWriter::fail(const char* name) {
  // A reader that stopped reading (`| head`) is not an error to report.
  if (errno == EPIPE) throw BrokenPipe();
  throw IoError(std::string("cannot write ") + name + ": " + std::strerror(errno));
}

void CsvWriter::finish(const char* name) {
  if (std::fflush(out_) != 0 || std::ferror(out_)) fail(name);
}

}  // namespace spp::output
