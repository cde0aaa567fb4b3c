#include "output/png_writer.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>

#include "output/atomic_file.h"
#include "output/io_error.h"

namespace spp::output {
namespace {

struct PngWrite {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWrite() { png_destroy_write_struct(&png, &info); }
};

void append(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void noFlush(png_structp) {}

// RGBA rows, top first, as an RGB PNG (the alpha byte skipped as filler).
std::vector<std::uint8_t> encodeRows(std::vector<png_bytep>& rows, int width, int height,
                                     int level) {
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<std::size_t>(width) * height / 8 + 1024);
  PngWrite w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (w.png == nullptr) throw IoError("libpng could not start");
  w.info = png_create_info_struct(w.png);
  if (w.info == nullptr) throw IoError("libpng could not start");
  // libpng reports errors by longjmp; nothing with a destructor is made
  // between here and the calls below.
  if (setjmp(png_jmpbuf(w.png))) throw IoError("libpng could not encode the image");
  png_set_write_fn(w.png, &out, append, noFlush);
  png_set_compression_level(w.png, level);
  png_set_filter(w.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  png_write_info(w.png, w.info);
  png_set_filler(w.png, 0, PNG_FILLER_AFTER);
  png_write_image(w.png, rows.data());
  png_write_end(w.png, nullptr);
  return out;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const std::uint8_t* rgba, int width, int height, int level) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(rgba + static_cast<std::size_t>(height - 1 - y) * width * 4);
  }
  return encodeRows(rows, width, height, level);
}

std::string pngVersion() { return png_get_libpng_ver(nullptr); }

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  AtomicFile file(path);
  std::fwrite(bytes.data(), 1, bytes.size(), file.handle());
  file.commit();
}

void writePng(const std::string& path, const std::uint8_t* rgba, int width, int height, int level) {
  writeBytes(path, encodePng(rgba, width, height, level));
}

void writePng(const std::string& path, const Image& image, int level) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.at(0, y));
  }
  writeBytes(path, encodeRows(rows, image.width, image.height, level));
}

}  // namespace spp::output
