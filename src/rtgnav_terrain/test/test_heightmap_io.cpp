#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "rtgnav_terrain/heightmap_io.hpp"

namespace rtgnav::terrain {
namespace {

namespace fs = std::filesystem;

class HeightmapIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test_name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    directory_ = fs::temp_directory_path() / ("rtgnav_heightmap_" + std::to_string(::getpid()) + "_" + test_name);
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  std::string path(const std::string& name) const { return (directory_ / name).string(); }

  void write_bytes(const std::string& file, const std::string& bytes) const {
    std::ofstream out(file, std::ios::binary);
    out << bytes;
  }
  std::string read_bytes(const std::string& file) const {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  fs::path directory_;
};

// A non-square grid with a wavy surface spanning most of the scale.
TerrainGrid wavy_grid() {
  TerrainGrid grid({1.5, -2.0}, 0.25, 37, 23);
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      grid.height_at_node(col, row) =
          static_cast<float>(2.0 + 3.0 * std::sin(0.3 * col) * std::cos(0.2 * row) + 0.1 * row);
    }
  }
  return grid;
}

void expect_heights_near(const TerrainGrid& expected, const TerrainGrid& actual, double tolerance_m) {
  ASSERT_EQ(actual.cols(), expected.cols());
  ASSERT_EQ(actual.rows(), expected.rows());
  for (size_t row = 0; row < expected.rows(); ++row) {
    for (size_t col = 0; col < expected.cols(); ++col) {
      ASSERT_NEAR(actual.height_at_node(col, row), expected.height_at_node(col, row), tolerance_m)
          << "node (" << col << ", " << row << ")";
    }
  }
}

// The message names the file and says what is wrong.
template <class Call>
void expect_error(Call&& call, const std::string& file, const std::string& fault) {
  try {
    call();
    ADD_FAILURE() << "no HeightmapError for " << file;
  } catch (const HeightmapError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(file), std::string::npos) << message;
    EXPECT_NE(message.find(fault), std::string::npos) << message;
  }
}

TEST_F(HeightmapIo, RoundTripsThroughPgmAndPng) {
  const TerrainGrid grid = wavy_grid();
  const HeightmapScale scale{10.0, -2.0};
  const double step_m = scale.height_scale_m / 65535;
  for (const std::string name : {"map.pgm", "map.png", "MAP.PNG"}) {
    SCOPED_TRACE(name);
    save_heightmap(grid, path(name), scale);
    const TerrainGrid loaded = load_heightmap(path(name), grid.origin_m(), grid.resolution_m(), scale);
    EXPECT_EQ(loaded.origin_m(), grid.origin_m());
    EXPECT_EQ(loaded.resolution_m(), grid.resolution_m());
    expect_heights_near(grid, loaded, step_m);
  }
  // Both formats hold the same samples.
  const TerrainGrid from_pgm = load_heightmap(path("map.pgm"), {0, 0}, 1.0, scale);
  const TerrainGrid from_png = load_heightmap(path("map.png"), {0, 0}, 1.0, scale);
  EXPECT_TRUE((from_pgm.elevation().array() == from_png.elevation().array()).all());
}

TEST_F(HeightmapIo, SavedPgmIsSixteenBitBigEndianWithTheTopRowFirst) {
  // A ramp in y: the image's first row is the grid's last (highest y, highest ground).
  TerrainGrid grid({0, 0}, 1.0, 3, 4);
  for (size_t row = 0; row < 4; ++row) {
    for (size_t col = 0; col < 3; ++col) grid.height_at_node(col, row) = static_cast<float>(row);
  }
  const HeightmapScale scale{3.0, 0.0};
  save_heightmap(grid, path("ramp.pgm"), scale);
  const std::string bytes = read_bytes(path("ramp.pgm"));
  const std::string header = "P5\n3 4\n65535\n";
  ASSERT_EQ(bytes.size(), header.size() + 3 * 4 * 2);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  const auto sample = [&](size_t image_row, size_t col) {
    const size_t at = header.size() + 2 * (image_row * 3 + col);
    return static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 8 |
           static_cast<unsigned char>(bytes[at + 1]);
  };
  EXPECT_EQ(sample(0, 0), 65535u);  // top of the image: y = 3 m, the full scale
  EXPECT_EQ(sample(1, 2), 43690u);  // 2/3 of 65535
  EXPECT_EQ(sample(3, 1), 0u);      // bottom: y = 0

  for (const std::string name : {"ramp.pgm", "ramp.png"}) {
    SCOPED_TRACE(name);
    save_heightmap(grid, path(name), scale);
    const TerrainGrid loaded = load_heightmap(path(name), {0, 0}, 1.0, scale);
    EXPECT_NEAR(loaded.height(1.0, 3.0), 3.0, 1e-6);  // the high end stays at large y
    EXPECT_NEAR(loaded.height(1.0, 0.0), 0.0, 1e-6);
  }
}

TEST_F(HeightmapIo, HeightsOutsideTheScaleAreClamped) {
  TerrainGrid grid({0, 0}, 1.0, 2, 2);
  grid.height_at_node(0, 0) = -5.0f;
  grid.height_at_node(1, 0) = 50.0f;
  grid.height_at_node(0, 1) = std::nanf("");
  grid.height_at_node(1, 1) = 1.0f;
  const HeightmapScale scale{4.0, 0.0};
  save_heightmap(grid, path("clamped.png"), scale);
  const TerrainGrid loaded = load_heightmap(path("clamped.png"), {0, 0}, 1.0, scale);
  EXPECT_EQ(loaded.height_at_node(0, 0), 0.0f);
  EXPECT_EQ(loaded.height_at_node(1, 0), 4.0f);
  EXPECT_EQ(loaded.height_at_node(0, 1), 0.0f);
  EXPECT_NEAR(loaded.height_at_node(1, 1), 1.0f, 4.0 / 65535);
}

TEST_F(HeightmapIo, LoadsAnEightBitPgmWithCommentsScaledBy255) {
  // 3 x 2, image row 0 (the top, grid row 1) first; comments between header fields.
  const std::string pixels = {0, 51, static_cast<char>(255), 102, static_cast<char>(204), 17};
  write_bytes(path("hand.pgm"), "P5\n# made by hand\n3 2\n# maxval next\n255\n" + pixels);
  const HeightmapScale scale{10.0, 1.0};
  const TerrainGrid grid = load_heightmap(path("hand.pgm"), {5.0, 6.0}, 0.5, scale);
  ASSERT_EQ(grid.cols(), 3u);
  ASSERT_EQ(grid.rows(), 2u);
  EXPECT_EQ(grid.origin_m(), Eigen::Vector2d(5.0, 6.0));
  const auto expected = [&](int value) { return static_cast<float>(1.0 + 10.0 * value / 255.0); };
  EXPECT_EQ(grid.height_at_node(0, 1), expected(0));
  EXPECT_EQ(grid.height_at_node(1, 1), expected(51));   // 3 m
  EXPECT_EQ(grid.height_at_node(2, 1), expected(255));  // 11 m: the full scale
  EXPECT_EQ(grid.height_at_node(0, 0), expected(102));
  EXPECT_EQ(grid.height_at_node(1, 0), expected(204));
  EXPECT_EQ(grid.height_at_node(2, 0), expected(17));
  EXPECT_FLOAT_EQ(grid.height_at_node(1, 1), 3.0f);
}

TEST_F(HeightmapIo, LoadsASixteenBitPgmWithAnyMaxval) {
  // maxval 1000 > 255: two bytes a sample, big-endian; height fraction = value / maxval.
  const std::string pixels = {0, 0, 0x01, static_cast<char>(0xf4), 0x03, static_cast<char>(0xe8),
                              0, 10};  // 0 500 1000 10
  write_bytes(path("wide.pgm"), "P5 2 2 1000\n" + pixels);
  const TerrainGrid grid = load_heightmap(path("wide.pgm"), {0, 0}, 1.0, {2.0, 0.0});
  EXPECT_FLOAT_EQ(grid.height_at_node(0, 1), 0.0f);
  EXPECT_FLOAT_EQ(grid.height_at_node(1, 1), 1.0f);
  EXPECT_FLOAT_EQ(grid.height_at_node(0, 0), 2.0f);
  EXPECT_FLOAT_EQ(grid.height_at_node(1, 0), 0.02f);
}

TEST_F(HeightmapIo, LoadsAnEightBitGrayPng) {
  const std::vector<png_byte> pixels = {255, 0, 51, 102};  // 2 x 2, top row first
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 2;
  image.height = 2;
  image.format = PNG_FORMAT_GRAY;
  ASSERT_NE(png_image_write_to_file(&image, path("gray8.png").c_str(), 0, pixels.data(), 0, nullptr), 0);
  const TerrainGrid grid = load_heightmap(path("gray8.png"), {0, 0}, 1.0, {5.0, 0.0});
  EXPECT_FLOAT_EQ(grid.height_at_node(0, 1), 5.0f);
  EXPECT_FLOAT_EQ(grid.height_at_node(1, 1), 0.0f);
  EXPECT_FLOAT_EQ(grid.height_at_node(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(grid.height_at_node(1, 0), 2.0f);
}

TEST_F(HeightmapIo, ErrorsNameTheFileAndTheFault) {
  const HeightmapScale scale;
  const auto load = [&](const std::string& file) { return [&, file] { load_heightmap(file, {0, 0}, 0.1, scale); }; };

  expect_error(load(path("missing.pgm")), path("missing.pgm"), "cannot open");
  expect_error(load(path("missing.png")), path("missing.png"), "cannot open");

  write_bytes(path("garbage.pgm"), "hello, this is not an image");
  expect_error(load(path("garbage.pgm")), path("garbage.pgm"), "not a binary PGM");
  write_bytes(path("ascii.pgm"), "P2\n2 2\n255\n0 1 2 3\n");
  expect_error(load(path("ascii.pgm")), path("ascii.pgm"), "not a binary PGM");
  write_bytes(path("garbage.png"), "hello, this is not an image");
  expect_error(load(path("garbage.png")), path("garbage.png"), "not a PNG");

  write_bytes(path("truncated.pgm"), "P5\n4 4\n65535\n" + std::string(20, 'x'));  // 32 bytes needed
  expect_error(load(path("truncated.pgm")), path("truncated.pgm"), "truncated data");
  write_bytes(path("no_width.pgm"), "P5\n# only a comment\n");
  expect_error(load(path("no_width.pgm")), path("no_width.pgm"), "bad PGM header");
  write_bytes(path("letters.pgm"), "P5\n3 x\n255\n");
  expect_error(load(path("letters.pgm")), path("letters.pgm"), "bad PGM header");
  write_bytes(path("maxval.pgm"), "P5\n2 2\n70000\n" + std::string(8, '\0'));
  expect_error(load(path("maxval.pgm")), path("maxval.pgm"), "maxval 70000");
  write_bytes(path("over.pgm"), "P5\n2 2\n100\n" + std::string(3, '\0') + "\xc8");
  expect_error(load(path("over.pgm")), path("over.pgm"), "exceeds maxval");
  write_bytes(path("thin.pgm"), "P5\n1 3\n255\n" + std::string(3, '\0'));
  expect_error(load(path("thin.pgm")), path("thin.pgm"), "at least 2 x 2");

  save_heightmap(wavy_grid(), path("whole.png"), scale);
  const std::string png = read_bytes(path("whole.png"));
  write_bytes(path("truncated.png"), png.substr(0, png.size() / 2));
  expect_error(load(path("truncated.png")), path("truncated.png"), "PNG read error");

  const std::vector<png_byte> rgb(2 * 2 * 3, 128);
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 2;
  image.height = 2;
  image.format = PNG_FORMAT_RGB;
  ASSERT_NE(png_image_write_to_file(&image, path("colour.png").c_str(), 0, rgb.data(), 0, nullptr), 0);
  expect_error(load(path("colour.png")), path("colour.png"), "unsupported colour type");

  write_bytes(path("map.tif"), "whatever");
  expect_error(load(path("map.tif")), path("map.tif"), "unknown extension '.tif'");
  expect_error(load(path("noextension")), path("noextension"), "unknown extension");
  expect_error([&] { save_heightmap(wavy_grid(), path("out.jpg"), scale); }, path("out.jpg"), "unknown extension");
  expect_error([&] { save_heightmap(wavy_grid(), path("no/such/dir/out.pgm"), scale); }, path("no/such/dir/out.pgm"),
               "cannot open for writing");
  expect_error([&] { save_heightmap(TerrainGrid(), path("empty.pgm"), scale); }, path("empty.pgm"), "empty");
  expect_error(
      [&] {
        load_heightmap(path("whole.png"), {0, 0}, 0.1, {0.0, 0.0});
      },
      path("whole.png"), "height_scale_m");
  expect_error([&] { load_heightmap(path("whole.png"), {0, 0}, -1.0, scale); }, path("whole.png"), "resolution_m");
}

}  // namespace
}  // namespace rtgnav::terrain
