// RGBA8 images: PNG in and out, and the comparison the golden-image tests use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace stuntman::render {

// Rows from the top of the picture down; 4 bytes per pixel (R, G, B, A).
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;

  const uint8_t* pixel(int x, int y) const { return &rgba[4 * (static_cast<size_t>(y) * size_t(width) + size_t(x))]; }
  // Reverses the row order (OpenGL reads rows bottom-up).
  void flipVertically();
};

// Writes a PNG to `path` + ".tmp" and renames it into place. Throws stuntman::Error on failure.
void writePng(const std::string& path, const Image& image);
// Reads a PNG (or any format stb_image knows) as RGBA8. Throws stuntman::Error on failure.
Image readPng(const std::string& path);

struct ImageDifference {
  double meanAbsolute = 0.0;     // mean |a - b| over R, G, B of every pixel, in 0..255
  double fractionOver = 0.0;     // fraction of pixels whose largest channel difference > threshold
  int maxChannel = 0;            // the largest channel difference seen
};

// Compares two images of the same size (throws stuntman::Error otherwise). `threshold` is the
// per-channel difference above which a pixel counts as different.
ImageDifference compareImages(const Image& a, const Image& b, int threshold = 24);
// |a - b| per channel, amplified ×4, opaque: for looking at a failed comparison.
Image differenceImage(const Image& a, const Image& b);

// Number of pixels whose colour differs from `rgb` by more than `tolerance` in some channel.
size_t countPixelsDifferentFrom(const Image& image, const uint8_t rgb[3], int tolerance = 8);

}  // namespace stuntman::render
