#include "png_image.h"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <unordered_set>

namespace tumble::testing {

RgbImage readPng(const std::filesystem::path& file) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str())) {
    throw std::runtime_error(file.string() + ": " + image.message);
  }
  image.format = PNG_FORMAT_RGB;
  RgbImage out{int(image.width), int(image.height),
               std::vector<std::uint8_t>(PNG_IMAGE_SIZE(image))};
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    png_image_free(&image);
    throw std::runtime_error(file.string() + ": " + image.message);
  }
  return out;
}

std::size_t distinctColours(const RgbImage& image) {
  std::unordered_set<std::uint32_t> seen;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    seen.insert(std::uint32_t(image.rgb[i]) << 16 | std::uint32_t(image.rgb[i + 1]) << 8 |
                image.rgb[i + 2]);
  }
  return seen.size();
}

std::array<double, 3> chromaticity(const std::array<int, 3>& rgb) {
  const double sum = rgb[0] + rgb[1] + rgb[2];
  if (sum <= 0.0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  return {rgb[0] / sum, rgb[1] / sum, rgb[2] / sum};
}

}  // namespace tumble::testing
