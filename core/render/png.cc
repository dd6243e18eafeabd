#include "core/render/png.h"

#include <csetjmp>
#include <cstring>
#include <vector>

#include <png.h>

namespace deformplan {
namespace {

struct WriteBuffer {
  std::string bytes;
  std::string error;
};

void AppendBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* buffer = static_cast<WriteBuffer*>(png_get_io_ptr(png));
  buffer->bytes.append(reinterpret_cast<const char*>(data), size);
}

void OnError(png_structp png, png_const_charp message) {
  auto* buffer = static_cast<WriteBuffer*>(png_get_error_ptr(png));
  buffer->error = message != nullptr ? message : "unknown libpng error";
  png_longjmp(png, 1);
}

}  // namespace

StatusOr<std::string> EncodePng(const RgbImage& image, int compression) {
  if (image.width <= 0 || image.height <= 0)
    return Status::Error("EncodePng: empty image (" + std::to_string(image.width) + " x " +
                         std::to_string(image.height) + ")");
  WriteBuffer buffer;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &buffer, OnError, nullptr);
  if (png == nullptr) return Status::Error("EncodePng: libpng could not start");
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y)
    rows[y] = const_cast<png_bytep>(image.at(0, y));
  // libpng reports errors by longjmp to here; nothing with a destructor is created after it.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return Status::Error("EncodePng: " + buffer.error);
  }
  png_set_write_fn(png, &buffer, AppendBytes, nullptr);
  png_set_compression_level(png, compression);
  // The sub filter alone: nearly the size of the adaptive choice at a fraction of its time.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::move(buffer.bytes);
}

StatusOr<RgbImage> DecodePng(const std::string& bytes, const std::string& source) {
  png_image header;
  std::memset(&header, 0, sizeof(header));
  header.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&header, bytes.data(), bytes.size()))
    return Status::Error(source + ": not a PNG (" + header.message + ")");
  header.format = PNG_FORMAT_RGB;
  RgbImage image(static_cast<int>(header.width), static_cast<int>(header.height));
  if (!png_image_finish_read(&header, nullptr, image.pixels.data(), 3 * header.width, nullptr)) {
    const std::string message = header.message;
    png_image_free(&header);
    return Status::Error(source + ": " + message);
  }
  return image;
}

}  // namespace deformplan
