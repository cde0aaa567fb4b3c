#pragma once

#include <cstddef>
#include <vector>

#include "frame/frame.h"
#include "frame/particle_view.h"
#include "frame/phase_portrait.h"
#include "util/enum_names.h"

// The frames of an animation: the particle, its phi-psi portrait, or both
// side by side, composed from the views of this layer.
namespace spp::frame {

enum class Layout { kParticle, kPortrait, kBoth };
inline constexpr util::NameTable<Layout, 3> kLayoutNames{{
    {"particle", Layout::kParticle},
    {"portrait", Layout::kPortrait},
    {"both", Layout::kBoth},
}};

inline bool showsPortrait(Layout layout) { return layout != Layout::kParticle; }

// The plot an animation's portrait starts from: the reduced equations' flow
// and fixed points, titled, with the key to the fixed-point marks.
PhasePortrait animationPortrait(const model::Parameters& parameters, const PortraitElements& show);

// The portrait at sample `now` of the path (phi, psi) of every sample: the
// attractor over the rendered window (from sample `first` on), faint; the
// last `recent` samples, bold; the state now.
PhasePortrait livePortrait(const PhasePortrait& still, const std::vector<Vec2>& path,
                           std::size_t first, std::size_t now, std::size_t recent);

// One frame in the layout; `live` is the portrait for the layouts that show one.
Frame describeAnimationFrame(Layout layout, const ParticleViewInput& particle,
                             const PhasePortrait* live);

}  // namespace spp::frame
