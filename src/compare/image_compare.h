#pragma once

#include <cstdint>
#include <string>

#include "output/image.h"

// Images compared by their decoded pixels, never their bytes: the same
// picture may be stored in many ways. Only the colour channels count (spp's
// images are opaque; alpha carries nothing a reader sees).
namespace spp::compare {

// When two images count as the same picture. Each default is chosen so that
// what a Mesa or FreeType update changes passes and what a real change of a
// figure does fails (docs/golden-images.md gives the measurements).
struct Thresholds {
  // A pixel differs when one of its colour channels differs by more than
  // this (of 255). Another rasteriser moves antialiased edges by a fraction
  // of their contrast (Mesa's softpipe against llvmpipe: 9 levels at most on
  // spp's figures); a shape that moves or changes colour moves its pixels by
  // most of theirs.
  int maxDiff = 16;
  // The share of pixels that may differ by more than that: none at the
  // golden tests' sizes (a pixel in 100,000), so that one letter of a label
  // fails.
  double fraction = 1e-5;
  // The root-mean-square difference over every colour channel of every
  // pixel, in levels of 255: many small changes add up here (softpipe
  // against llvmpipe: 0.02 to 0.1).
  double rms = 0.25;
};

struct Comparison {
  bool sameSize = false;
  bool identical = false;
  int width = 0, height = 0;   // of the expected image
  int largest = 0;             // the largest difference of a colour channel
  std::int64_t differing = 0;  // pixels beyond maxDiff
  double fraction = 0;         // differing / pixels
  double rms = 0;

  bool matches(const Thresholds& t) const {
    return sameSize && (identical || (fraction <= t.fraction && rms <= t.rms));
  }
  // "12 pixels (0.0234 %) beyond 64, largest 255, rms 0.81", or why not comparable.
  std::string summary() const;
};

Comparison compareImages(const output::Image& expected, const output::Image& actual, int maxDiff);

// What differs, made visible: the expected image faded to a light grey, each
// difference drawn over it in red, amplified so that one level shows and
// anything beyond `maxDiff` is full red. Images of different sizes: the
// larger canvas, the missing part in red.
output::Image differenceImage(const output::Image& expected, const output::Image& actual,
                              int maxDiff);

}  // namespace spp::compare
