#include "render/vector_format.h"

#include <cctype>
#include <string>

namespace spp::render {

std::optional<VectorFormat> vectorFormatOf(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return {};
  std::string extension(path.substr(dot + 1));
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == "pdf") return VectorFormat::kPdf;
  if (extension == "svg") return VectorFormat::kSvg;
  if (extension == "eps") return VectorFormat::kEps;
  return {};
}

}  // namespace spp::render
