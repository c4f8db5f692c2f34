#include "png_writer.h"

#include <png.h>

#include <cstdio>
#include <memory>

#include "tumble/error.h"

namespace tumble::viewer {

void writePng(const Image& image, const std::filesystem::path& file) {
  const auto fail = [&](const std::string& why) {
    throw Error("png = " + file.string() + ": " + why);
  };
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != std::size_t(image.width) * image.height * 3) {
    fail("no image to write");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(file.c_str(), "wb"), std::fclose);
  if (!out) fail("cannot open for writing");

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    fail("out of memory");
  }
  // libpng reports errors by longjmp; nothing with a destructor is created between here and
  // the end of the writes.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail("write failed (disk full?)");
  }
  png_init_io(png, out.get());
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 9);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgb.data() + std::size_t(y) * image.width * 3);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(out.get()) != 0) fail("write failed (disk full?)");
}

}  // namespace tumble::viewer
