#pragma once

#include "util/enum_names.h"

namespace spp::render {

// How the renderer smooths edges: coverage from signed distances in the
// shaders (one-pixel feather), 4x multisampling with every sample shaded, or
// none (hard edges, for a fast preview).
enum class Antialias { kAnalytic, kMsaa4, kNone };
inline constexpr util::NameTable<Antialias, 3> kAntialiasNames{{
    {"analytic", Antialias::kAnalytic},
    {"msaa4", Antialias::kMsaa4},
    {"none", Antialias::kNone},
}};

}  // namespace spp::render
