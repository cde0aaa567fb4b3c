#include "render/cairo_document.h"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>

#include <cctype>
#include <map>

namespace spp::render {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// PostScript's DSC comments carry the time of writing; the figure does not.
std::string withoutCreationDate(const std::string& eps) {
  const std::string key = "%%CreationDate:";
  const std::size_t at = eps.find("\n" + key);
  if (at == std::string::npos) return eps;
  const std::size_t end = eps.find('\n', at + 1);
  return eps.substr(0, at) + (end == std::string::npos ? "" : eps.substr(end));
}

// cairo names an SVG's surfaces by a count over the whole process
// (id="surface6"): the same figure drawn second would differ.
std::string withSurfacesNumberedFromOne(const std::string& svg) {
  const std::string key = "surface";
  std::map<std::string, std::string> renamed;
  std::string out;
  out.reserve(svg.size());
  std::size_t from = 0;
  for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, from)) {
    std::size_t end = at + key.size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    out.append(svg, from, end - from);
    if (end > at + key.size()) {
      const std::string number = svg.substr(at + key.size(), end - at - key.size());
      const auto it = renamed.try_emplace(number, std::to_string(renamed.size() + 1)).first;
      out.resize(out.size() - number.size());
      out += it->second;
    }
    from = end;
  }
  out.append(svg, from);
  return out;
}

}  // namespace

CairoDocument::CairoDocument(VectorFormat format, double widthPt, double heightPt)
    : format_(format) {
  switch (format) {
    case VectorFormat::kPdf:
      surface_.reset(cairo_pdf_surface_create_for_stream(append, &bytes_, widthPt, heightPt));
      // An empty date: cairo writes no /CreationDate.
      cairo_pdf_surface_set_metadata(surface_.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
      break;
    case VectorFormat::kSvg:
      surface_.reset(cairo_svg_surface_create_for_stream(append, &bytes_, widthPt, heightPt));
      break;
    case VectorFormat::kEps:
      surface_.reset(cairo_ps_surface_create_for_stream(append, &bytes_, widthPt, heightPt));
      cairo_ps_surface_set_eps(surface_.get(), 1);
      break;
  }
  checkCairo(cairo_surface_status(surface_.get()), "to start the document");
}

std::string CairoDocument::finish() {
  cairo_surface_finish(surface_.get());
  checkCairo(cairo_surface_status(surface_.get()), "to finish the document");
  switch (format_) {
    case VectorFormat::kPdf:
      return std::move(bytes_);
    case VectorFormat::kSvg:
      return withSurfacesNumberedFromOne(bytes_);
    case VectorFormat::kEps:
      return withoutCreationDate(bytes_);
  }
  return std::move(bytes_);
}

}  // namespace spp::render
