#include "stuntman/render/image.hpp"

#include "stuntman/error.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace stuntman::render {

void Image::flipVertically() {
  const size_t row = 4 * static_cast<size_t>(width);
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(rgba.begin() + static_cast<long>(row * size_t(y)), rgba.begin() + static_cast<long>(row * size_t(y + 1)),
                     rgba.begin() + static_cast<long>(row * size_t(height - 1 - y)));
}

void writePng(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != 4 * size_t(image.width) * size_t(image.height))
    throw Error(path + ": cannot write an empty or malformed image");
  const std::string tmp = path + ".tmp";
  if (!stbi_write_png(tmp.c_str(), image.width, image.height, 4, image.rgba.data(), 4 * image.width)) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot write the PNG (is the folder there and writable?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot rename " + tmp + " into place: " + ec.message());
  }
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) throw Error(path + ": cannot read the image");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + 4 * size_t(w) * size_t(h));
  stbi_image_free(data);
  return img;
}

ImageDifference compareImages(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height)
    throw Error("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                std::to_string(b.width) + "x" + std::to_string(b.height));
  ImageDifference d;
  const size_t n = size_t(a.width) * size_t(a.height);
  if (n == 0) return d;
  double sum = 0;
  size_t over = 0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgba[4 * i + size_t(c)]) - int(b.rgba[4 * i + size_t(c)]));
      sum += diff;
      worst = std::max(worst, diff);
    }
    if (worst > threshold) ++over;
    d.maxChannel = std::max(d.maxChannel, worst);
  }
  d.meanAbsolute = sum / (3.0 * double(n));
  d.fractionOver = double(over) / double(n);
  return d;
}

Image differenceImage(const Image& a, const Image& b) {
  Image d;
  d.width = std::min(a.width, b.width);
  d.height = std::min(a.height, b.height);
  d.rgba.assign(4 * size_t(d.width) * size_t(d.height), 255);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const int diff = std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c]));
        d.rgba[4 * (size_t(y) * size_t(d.width) + size_t(x)) + size_t(c)] = uint8_t(std::min(255, 4 * diff));
      }
  return d;
}

size_t countPixelsDifferentFrom(const Image& image, const uint8_t rgb[3], int tolerance) {
  size_t count = 0;
  const size_t n = size_t(image.width) * size_t(image.height);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(image.rgba[4 * i + size_t(c)]) - int(rgb[c])) > tolerance) {
        ++count;
        break;
      }
  return count;
}

}  // namespace stuntman::render
