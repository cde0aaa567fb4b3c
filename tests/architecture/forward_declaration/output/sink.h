#pragma once

// A fixture, never compiled: an output/ header that names frame/ by a
// forward declaration and no include. check_layers.cmake must refuse it.
namespace spp::frame {
struct Frame;
}

namespace spp::output {
void describe(const frame::Frame& f);
}
