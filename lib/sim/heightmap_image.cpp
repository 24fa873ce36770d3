// PNG decoding with libpng itself, not OpenCV's imgcodecs: imgcodecs links GDAL and about 130
// further libraries into libstride, whose symbol relocation cost every stride process ~0.1 s of
// CPU at start-up (every stage of every run, for a decoder only simulate's heightmap terrains
// use). libpng's low-level API is used because its simplified API applies gamma conversions
// to 16-bit data; heights need the stored sample values.
#include "stride/sim/heightmap_image.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace stride::sim {

namespace {

struct MemoryInput {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
};

void readFromMemory(png_structp png, png_bytep into, png_size_t n) {
  auto* in = static_cast<MemoryInput*>(png_get_io_ptr(png));
  if (in->bytes.size() - in->at < n) png_error(png, "truncated PNG data");
  std::memcpy(into, in->bytes.data() + in->at, n);
  in->at += n;
}

// libpng reports through longjmp; the message is kept for the exception.
void onError(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  *text = message;
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

}  // namespace

HeightmapImage decodeHeightmapImage(std::span<const std::uint8_t> bytes, const std::string& what) {
  if (bytes.empty()) throw std::runtime_error(what + ": empty image");
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0)
    throw std::runtime_error(what + ": not a PNG image");
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, onError, onWarning);
  if (png == nullptr) throw std::runtime_error(what + ": cannot start the PNG decoder");
  png_infop info = png_create_info_struct(png);
  MemoryInput input{bytes};
  HeightmapImage out;
  std::vector<png_bytep> rows;
  std::vector<std::uint8_t> data;
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(what + ": not a PNG image libpng can decode: " + error);
  }
  png_set_read_fn(png, &input, readFromMemory);
  // Bounds the decoder's work on hostile files (also libpng's default).
  png_set_user_limits(png, 1000000, 1000000);
  png_read_info(png, info);
  const png_byte colour = png_get_color_type(png, info);
  // Grey as stored (1, 2, 4 bits scaled to 8); colour converted to grey; alpha dropped.
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (colour & PNG_COLOR_MASK_COLOR) png_set_rgb_to_gray_fixed(png, 1, -1, -1);
  if (colour & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int depth = png_get_bit_depth(png, info);
  const std::size_t width = png_get_image_width(png, info);
  const std::size_t height = png_get_image_height(png, info);
  const std::size_t stride = png_get_rowbytes(png, info);
  if (png_get_channels(png, info) != 1 || (depth != 8 && depth != 16))
    png_error(png, "heightmap images must be grey with 8 or 16 bits per pixel");
  // The decoded image is allocated before its data is read: a 70-byte file claiming
  // 100000 x 100000 pixels took 20 GB and minutes. The bound is the scenario's for the
  // heightfield itself (64 million nodes).
  if (static_cast<double>(width) * static_cast<double>(height) > kMaxHeightmapPixels) {
    // A plain buffer: png_error longjmps, so no destructor would free a std::string here.
    char message[120];
    std::snprintf(message, sizeof message,
                  "image of %zu x %zu pixels exceeds the limit of 64 million pixels", width,
                  height);
    png_error(png, message);
  }
  data.resize(stride * height);
  rows.resize(height);
  for (std::size_t r = 0; r < height; ++r) rows[r] = data.data() + r * stride;
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);

  out.rows = static_cast<int>(height);
  out.cols = static_cast<int>(width);
  out.bit_depth = depth;
  out.pixels.resize(width * height);
  for (std::size_t r = 0; r < height; ++r) {
    const std::uint8_t* row = rows[r];
    for (std::size_t c = 0; c < width; ++c) {
      // PNG stores 16-bit samples big-endian.
      out.pixels[r * width + c] =
          depth == 8 ? row[c] : static_cast<std::uint16_t>((row[2 * c] << 8) | row[2 * c + 1]);
    }
  }
  return out;
}

}  // namespace stride::sim
