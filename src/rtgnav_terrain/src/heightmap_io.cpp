#include "rtgnav_terrain/heightmap_io.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

namespace rtgnav::terrain {
namespace {

constexpr uint32_t kMaxValue16 = 65535;

// Samples in image order: row 0 at the top, value / max_value is the height fraction.
struct GrayImage {
  size_t width = 0, height = 0;
  uint32_t max_value = kMaxValue16;
  std::vector<uint16_t> samples;
};

enum class Format { kPgm, kPng };

[[noreturn]] void fail(const std::string& path, const std::string& fault) {
  throw HeightmapError("heightmap '" + path + "': " + fault);
}

Format format_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  std::string extension =
      (dot == std::string::npos || (slash != std::string::npos && dot < slash)) ? "" : path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".pgm") return Format::kPgm;
  if (extension == ".png") return Format::kPng;
  fail(path, "unknown extension '" + extension + "' (expected .pgm or .png)");
}

bool host_is_little_endian() {
  const uint16_t probe = 1;
  unsigned char first_byte = 0;
  std::memcpy(&first_byte, &probe, 1);
  return first_byte == 1;
}

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open_file(const std::string& path, const char* mode) {
  File file(std::fopen(path.c_str(), mode), &std::fclose);
  if (!file)
    fail(path,
         std::string("cannot open for ") + (mode[0] == 'r' ? "reading" : "writing") + ": " + std::strerror(errno));
  return file;
}

// ---- PGM (Netpbm P5) ----

// Reads the header's next unsigned decimal, skipping whitespace and '#' comments. At most
// 2^31 - 1, so width * height * 2 cannot overflow.
uint64_t pgm_header_number(const std::vector<unsigned char>& bytes, size_t& at, const std::string& path,
                           const char* field) {
  while (at < bytes.size()) {
    if (std::isspace(bytes[at])) {
      ++at;
    } else if (bytes[at] == '#') {
      while (at < bytes.size() && bytes[at] != '\n' && bytes[at] != '\r') ++at;
    } else {
      break;
    }
  }
  if (at >= bytes.size() || !std::isdigit(bytes[at])) fail(path, std::string("bad PGM header: no ") + field);
  uint64_t value = 0;
  while (at < bytes.size() && std::isdigit(bytes[at])) {
    value = value * 10 + static_cast<uint64_t>(bytes[at++] - '0');
    if (value > 0x7fffffff) fail(path, std::string("bad PGM header: ") + field + " too large");
  }
  return value;
}

GrayImage read_pgm(const std::string& path) {
  std::vector<unsigned char> bytes;
  {
    File file = open_file(path, "rb");
    unsigned char buffer[1 << 16];
    size_t got;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0)
      bytes.insert(bytes.end(), buffer, buffer + got);
    if (std::ferror(file.get())) fail(path, "read error");
  }
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] != '5') fail(path, "not a binary PGM (P5) file");
  size_t at = 2;
  GrayImage image;
  image.width = pgm_header_number(bytes, at, path, "width");
  image.height = pgm_header_number(bytes, at, path, "height");
  const uint64_t max_value = pgm_header_number(bytes, at, path, "maxval");
  if (image.width == 0 || image.height == 0) fail(path, "bad PGM header: zero width or height");
  if (max_value == 0 || max_value > kMaxValue16) {
    fail(path, "bad PGM header: maxval " + std::to_string(max_value) + " outside [1, 65535]");
  }
  image.max_value = static_cast<uint32_t>(max_value);
  // Exactly one whitespace byte separates the header from the raster.
  if (at >= bytes.size() || !std::isspace(bytes[at])) fail(path, "bad PGM header: no whitespace after maxval");
  ++at;
  const size_t bytes_per_sample = max_value > 255 ? 2 : 1;
  const uint64_t sample_count = static_cast<uint64_t>(image.width) * image.height;
  const uint64_t needed = sample_count * bytes_per_sample, available = bytes.size() - at;
  if (available < needed) {
    fail(path, "truncated data: " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                   " samples need " + std::to_string(needed) + " bytes, the file has " + std::to_string(available));
  }
  image.samples.resize(sample_count);
  const unsigned char* raster = bytes.data() + at;
  for (size_t i = 0; i < sample_count; ++i) {
    const uint32_t value = bytes_per_sample == 2 ? (uint32_t{raster[2 * i]} << 8 | raster[2 * i + 1]) : raster[i];
    if (value > image.max_value) {
      fail(path, "bad data: sample " + std::to_string(value) + " exceeds maxval " + std::to_string(max_value));
    }
    image.samples[i] = static_cast<uint16_t>(value);
  }
  return image;
}

void write_pgm(const std::string& path, const GrayImage& image) {
  File file = open_file(path, "wb");
  const std::string header = "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n" +
                             std::to_string(kMaxValue16) + "\n";
  std::vector<unsigned char> raster(2 * image.samples.size());
  for (size_t i = 0; i < image.samples.size(); ++i) {
    raster[2 * i] = static_cast<unsigned char>(image.samples[i] >> 8);  // big-endian, as Netpbm requires
    raster[2 * i + 1] = static_cast<unsigned char>(image.samples[i] & 0xff);
  }
  const bool written = std::fwrite(header.data(), 1, header.size(), file.get()) == header.size() &&
                       std::fwrite(raster.data(), 1, raster.size(), file.get()) == raster.size();
  if (!written || std::fclose(file.release()) != 0) fail(path, "write failed");
}

// ---- PNG (libpng) ----

// libpng reports errors through a callback that must not return: it keeps the message
// and longjmps back to png_guarded's setjmp. Only png_guarded's frame and the libpng calls
// inside a step are jumped over, so each step only calls libpng and stores through
// references: no C++ object with a destructor is skipped and no local of the setjmp
// frame is changed before the jump.
struct PngErrorState {
  char message[256] = "";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // e.g. an unknown chunk: nothing the caller can act on

// Runs step; false if libpng raised an error inside it.
template <class Step>
bool png_guarded(png_structp png, Step&& step) {
  if (setjmp(png_jmpbuf(png))) return false;
  step();
  return true;
}

struct PngReader {
  PngErrorState error;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct PngWriter {
  PngErrorState error;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWriter() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

// libpng itself caps width and height at 1e6; this keeps the buffer to a sane size too.
constexpr uint64_t kMaxPngPixels = uint64_t{1} << 28;

GrayImage read_png(const std::string& path) {
  File file = open_file(path, "rb");
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    fail(path, "not a PNG file");
  }
  PngReader reader;
  reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader.error, on_png_error, on_png_warning);
  if (!reader.png || !(reader.info = png_create_info_struct(reader.png))) fail(path, "libpng: out of memory");
  const auto read_error = [&] { fail(path, std::string("PNG read error: ") + reader.error.message); };

  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
  if (!png_guarded(reader.png, [&] {
        png_init_io(reader.png, file.get());
        png_set_sig_bytes(reader.png, sizeof signature);
        png_read_info(reader.png, reader.info);
        width = png_get_image_width(reader.png, reader.info);
        height = png_get_image_height(reader.png, reader.info);
        bit_depth = png_get_bit_depth(reader.png, reader.info);
        colour_type = png_get_color_type(reader.png, reader.info);
      })) {
    read_error();
  }
  if (colour_type != PNG_COLOR_TYPE_GRAY) {
    fail(path,
         "unsupported colour type " + std::to_string(colour_type) + " (expected grayscale without alpha, type 0)");
  }
  if (bit_depth != 8 && bit_depth != 16) {
    fail(path, "unsupported bit depth " + std::to_string(bit_depth) + " (expected 8 or 16)");
  }
  if (static_cast<uint64_t>(width) * height > kMaxPngPixels) {
    fail(path, std::to_string(width) + " x " + std::to_string(height) + " pixels is too large");
  }

  size_t row_bytes = 0;
  if (!png_guarded(reader.png, [&] {
        if (bit_depth == 16 && host_is_little_endian()) png_set_swap(reader.png);  // PNG stores network byte order
        png_set_interlace_handling(reader.png);
        png_read_update_info(reader.png, reader.info);
        row_bytes = png_get_rowbytes(reader.png, reader.info);
      })) {
    read_error();
  }
  const size_t bytes_per_sample = bit_depth == 16 ? 2 : 1;
  if (row_bytes != bytes_per_sample * width) fail(path, "unexpected PNG row size " + std::to_string(row_bytes));
  std::vector<png_byte> pixels(row_bytes * height);
  std::vector<png_bytep> rows(height);
  for (size_t row = 0; row < height; ++row) rows[row] = pixels.data() + row * row_bytes;
  if (!png_guarded(reader.png, [&] {
        png_read_image(reader.png, rows.data());
        png_read_end(reader.png, nullptr);
      })) {
    read_error();
  }

  GrayImage image;
  image.width = width;
  image.height = height;
  image.max_value = bit_depth == 16 ? kMaxValue16 : 255;
  image.samples.resize(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < image.samples.size(); ++i) {
    if (bit_depth == 16) {
      std::memcpy(&image.samples[i], pixels.data() + 2 * i, sizeof(uint16_t));  // host order after png_set_swap
    } else {
      image.samples[i] = pixels[i];
    }
  }
  return image;
}

void write_png(const std::string& path, const GrayImage& image) {
  File file = open_file(path, "wb");
  PngWriter writer;
  writer.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &writer.error, on_png_error, on_png_warning);
  if (!writer.png || !(writer.info = png_create_info_struct(writer.png))) fail(path, "libpng: out of memory");
  std::vector<uint16_t> samples = image.samples;  // png_write_image wants non-const rows
  std::vector<png_bytep> rows(image.height);
  for (size_t row = 0; row < image.height; ++row) {
    rows[row] = reinterpret_cast<png_bytep>(samples.data() + row * image.width);
  }
  if (!png_guarded(writer.png, [&] {
        png_init_io(writer.png, file.get());
        png_set_IHDR(writer.png, writer.info, static_cast<png_uint_32>(image.width),
                     static_cast<png_uint_32>(image.height), 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(writer.png, writer.info);
        if (host_is_little_endian()) png_set_swap(writer.png);  // host order in, network order in the file
        png_write_image(writer.png, rows.data());
        png_write_end(writer.png, nullptr);
      })) {
    fail(path, std::string("PNG write error: ") + writer.error.message);
  }
  if (std::fclose(file.release()) != 0) fail(path, "write failed");
}

void require_scale(const std::string& path, const HeightmapScale& scale) {
  if (!(scale.height_scale_m > 0) || !std::isfinite(scale.height_scale_m) || !std::isfinite(scale.offset_m)) {
    std::ostringstream fault;
    fault << "height_scale_m " << scale.height_scale_m << " must be finite and > 0, offset_m " << scale.offset_m
          << " finite";
    fail(path, fault.str());
  }
}

}  // namespace

TerrainGrid load_heightmap(const std::string& path, const Eigen::Vector2d& origin_m, double resolution_m,
                           const HeightmapScale& scale) {
  const Format format = format_of(path);
  require_scale(path, scale);
  if (!(resolution_m > 0) || !std::isfinite(resolution_m)) {
    fail(path, "resolution_m " + std::to_string(resolution_m) + " must be finite and > 0");
  }
  const GrayImage image = format == Format::kPgm ? read_pgm(path) : read_png(path);
  if (image.width < 2 || image.height < 2) {
    fail(path, std::to_string(image.width) + " x " + std::to_string(image.height) +
                   " pixels; a terrain grid needs at least 2 x 2");
  }
  TerrainGrid grid(origin_m, resolution_m, image.width, image.height);
  const double metres_per_value = scale.height_scale_m / image.max_value;
  for (size_t image_row = 0; image_row < image.height; ++image_row) {
    const size_t grid_row = image.height - 1 - image_row;  // the image's top row is the grid's largest y
    for (size_t col = 0; col < image.width; ++col) {
      grid.height_at_node(col, grid_row) =
          static_cast<float>(scale.offset_m + metres_per_value * image.samples[image_row * image.width + col]);
    }
  }
  return grid;
}

void save_heightmap(const TerrainGrid& grid, const std::string& path, const HeightmapScale& scale) {
  const Format format = format_of(path);
  require_scale(path, scale);
  if (grid.cols() < 2 || grid.rows() < 2 || !grid.has_layer(TerrainGrid::kElevation)) fail(path, "the grid is empty");
  GrayImage image;
  image.width = grid.cols();
  image.height = grid.rows();
  image.samples.resize(image.width * image.height);
  for (size_t image_row = 0; image_row < image.height; ++image_row) {
    const size_t grid_row = image.height - 1 - image_row;
    for (size_t col = 0; col < image.width; ++col) {
      const double fraction = (grid.height_at_node(col, grid_row) - scale.offset_m) / scale.height_scale_m;
      // Clamped to the representable range; NaN falls to 0 (the negated test catches it).
      const double clamped = !(fraction > 0) ? 0.0 : std::min(fraction, 1.0);
      image.samples[image_row * image.width + col] = static_cast<uint16_t>(std::lround(clamped * kMaxValue16));
    }
  }
  if (format == Format::kPgm) {
    write_pgm(path, image);
  } else {
    write_png(path, image);
  }
}

}  // namespace rtgnav::terrain
