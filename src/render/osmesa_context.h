#pragma once

#include <GL/osmesa.h>

#include <cstdint>
#include <string>
#include <vector>

namespace spp::render {

// A headless OpenGL 4.5 core-profile context of Mesa (llvmpipe) drawing into a
// buffer of ours: after glFinish the default framebuffer's pixels are there,
// RGBA, bottom row first. Move-only; destroys the context once.
class OsMesaContext {
 public:
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;
  OsMesaContext(OsMesaContext&& other) noexcept;
  OsMesaContext& operator=(OsMesaContext&&) = delete;

  // Makes this context the thread's current one, drawing into its buffer:
  // every GL call goes to the current context, so each user of a context
  // makes it current before drawing into it or deleting its objects.
  void makeCurrent();

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  // bottom-up RGBA
  std::string description() const;  // "4.5 (Core Profile) Mesa 22.3.6, llvmpipe ..."

 private:
  OSMesaContext context_ = nullptr;
  int width_;
  int height_;
  std::vector<std::uint8_t> pixels_;
};

// The GL version and renderer of a context made for the question
// ("4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)").
std::string glVersion();

}  // namespace spp::render
