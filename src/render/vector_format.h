#pragma once

#include <optional>
#include <string_view>

namespace spp::render {

enum class VectorFormat { kPdf, kSvg, kEps };

// By the file's extension, in any case: .pdf, .svg, .eps; none for another.
std::optional<VectorFormat> vectorFormatOf(std::string_view path);

}  // namespace spp::render
