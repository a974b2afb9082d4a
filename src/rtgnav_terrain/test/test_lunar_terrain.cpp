#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "rtgnav_terrain/lunar_terrain.hpp"

namespace rtgnav::terrain {
namespace {

// Everything off: a flat plane at zero, to which a test switches on what it looks at.
LunarTerrainParameters flat_parameters(double size_m, double resolution_m = 0.1) {
  LunarTerrainParameters p;
  p.size_m = {size_m, size_m};
  p.resolution_m = resolution_m;
  p.hills.count = 0;
  p.craters.count = 0;
  p.rocks.count = 0;
  p.roughness.amplitude_m = 0.0;
  return p;
}

bool same_heights(const TerrainGrid& a, const TerrainGrid& b) {
  return a.cols() == b.cols() && a.rows() == b.rows() && (a.elevation().array() == b.elevation().array()).all();
}

// Largest height over the nodes strictly within radius_m of centre_m.
double max_height_within(const TerrainGrid& grid, const Eigen::Vector2d& centre_m, double radius_m) {
  double highest = -std::numeric_limits<double>::infinity();
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      if ((grid.node_position(col, row) - centre_m).norm() < radius_m) {
        highest = std::max(highest, static_cast<double>(grid.height_at_node(col, row)));
      }
    }
  }
  return highest;
}

TEST(CraterProfile, HandValues) {
  const double diameter_m = 10.0, depth_m = 2.0, rim_m = 0.4, radius_m = 5.0;
  EXPECT_DOUBLE_EQ(crater_profile(0.0, diameter_m, depth_m, rim_m), rim_m - depth_m);     // floor
  EXPECT_DOUBLE_EQ(crater_profile(2.5, diameter_m, depth_m, rim_m), -1.1);                // 0.4 - 2 + 2 * 0.5^2
  EXPECT_DOUBLE_EQ(crater_profile(radius_m, diameter_m, depth_m, rim_m), rim_m);          // rim crest
  EXPECT_DOUBLE_EQ(crater_profile(2 * radius_m, diameter_m, depth_m, rim_m), rim_m / 8);  // ejecta (R/r)^3
  EXPECT_DOUBLE_EQ(crater_profile(3 * radius_m, diameter_m, depth_m, rim_m), rim_m / 27);
  EXPECT_DOUBLE_EQ(crater_profile(-2.5, diameter_m, depth_m, rim_m), crater_profile(2.5, diameter_m, depth_m, rim_m));
  // Continuous at the rim, and the crest is the highest point.
  EXPECT_NEAR(crater_profile(radius_m - 1e-9, diameter_m, depth_m, rim_m),
              crater_profile(radius_m + 1e-9, diameter_m, depth_m, rim_m), 1e-8);
  for (double r_m = 0; r_m < 30; r_m += 0.05) EXPECT_LE(crater_profile(r_m, diameter_m, depth_m, rim_m), rim_m);
  EXPECT_THROW(crater_profile(1.0, 0.0, depth_m, rim_m), std::invalid_argument);
}

TEST(LunarTerrain, SameSeedGivesIdenticalHeights) {
  const LunarTerrainParameters p;  // the defaults: 60 m x 60 m at 0.1 m, everything on
  const LunarTerrain a = generate_lunar_terrain(p);
  const LunarTerrain b = generate_lunar_terrain(p);
  ASSERT_EQ(a.grid.cols(), 601u);
  ASSERT_EQ(a.grid.rows(), 601u);
  EXPECT_TRUE(same_heights(a.grid, b.grid));
  ASSERT_EQ(a.craters.size(), b.craters.size());
  ASSERT_EQ(a.rocks.size(), b.rocks.size());
  for (size_t i = 0; i < a.craters.size(); ++i) {
    EXPECT_EQ(a.craters[i].centre_m, b.craters[i].centre_m);
    EXPECT_EQ(a.craters[i].diameter_m, b.craters[i].diameter_m);
  }
  for (size_t i = 0; i < a.rocks.size(); ++i) EXPECT_EQ(a.rocks[i].centre_m, b.rocks[i].centre_m);
  EXPECT_EQ(a.craters.size(), 10u);
  EXPECT_EQ(a.rocks.size(), 150u);
  EXPECT_TRUE(a.grid.elevation().allFinite());
  EXPECT_GT(a.grid.elevation().maxCoeff() - a.grid.elevation().minCoeff(), 1.0f);  // hills and craters are there
}

TEST(LunarTerrain, DifferentSeedGivesDifferentTerrain) {
  LunarTerrainParameters p = flat_parameters(20.0);
  p.craters.count = 3;
  p.rocks.count = 20;
  p.hills.count = 2;
  p.roughness.amplitude_m = 0.02;
  const LunarTerrain a = generate_lunar_terrain(p);
  p.seed = 2;
  const LunarTerrain b = generate_lunar_terrain(p);
  EXPECT_FALSE(same_heights(a.grid, b.grid));
  ASSERT_FALSE(a.craters.empty());
  EXPECT_NE(a.craters.front().centre_m, b.craters.front().centre_m);
}

TEST(LunarTerrain, DefaultTerrainGeneratesQuickly) {
  const auto start = std::chrono::steady_clock::now();
  const LunarTerrain terrain = generate_lunar_terrain(LunarTerrainParameters{});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "default 60 m x 60 m @ 0.1 m terrain (" << terrain.grid.cols() << " x " << terrain.grid.rows()
            << " nodes) generated in " << seconds * 1e3 << " ms\n";
  RecordProperty("generation_ms", std::to_string(seconds * 1e3));
  EXPECT_LT(seconds, 2.0);  // generous: debug builds on a busy machine; it takes ~10 ms here
}

TEST(LunarTerrain, SingleCraterMatchesConfiguredRatios) {
  LunarTerrainParameters p = flat_parameters(50.0);
  p.craters.count = 1;
  p.craters.diameter_m = {8.0, 8.0};
  const LunarTerrain terrain = generate_lunar_terrain(p);
  ASSERT_EQ(terrain.craters.size(), 1u);
  const CraterFeature& crater = terrain.craters.front();
  EXPECT_DOUBLE_EQ(crater.diameter_m, 8.0);
  EXPECT_DOUBLE_EQ(crater.depth_m, 0.2 * 8.0);
  EXPECT_DOUBLE_EQ(crater.rim_height_m, 0.04 * 8.0);
  // Wholly inside the map.
  EXPECT_GE(crater.centre_m.minCoeff(), 4.0);
  EXPECT_LE(crater.centre_m.maxCoeff(), 46.0);

  const Layer& z = terrain.grid.elevation();
  const double crest_m = z.maxCoeff(), floor_m = z.minCoeff();
  // The far surroundings: the map corner farthest from the crater.
  const Eigen::Vector2d far_corner(crater.centre_m.x() < 25 ? 50 : 0, crater.centre_m.y() < 25 ? 50 : 0);
  ASSERT_GT((far_corner - crater.centre_m).norm(), 5 * 4.0);
  const double far_m = terrain.grid.height(far_corner.x(), far_corner.y());
  EXPECT_EQ(far_m, 0.0);
  EXPECT_NEAR((crest_m - floor_m) / crater.diameter_m, p.craters.depth_to_diameter, 0.05 * p.craters.depth_to_diameter);
  EXPECT_NEAR((crest_m - far_m) / crater.diameter_m, p.craters.rim_height_to_diameter,
              0.05 * p.craters.rim_height_to_diameter);
  // The floor is at the centre and the bowl follows the profile.
  EXPECT_NEAR(terrain.grid.height(crater.centre_m.x(), crater.centre_m.y()), floor_m, 0.01);
  const double floor_profile_m = crater_profile(0.0, crater.diameter_m, crater.depth_m, crater.rim_height_m);
  EXPECT_NEAR(floor_m, floor_profile_m, 0.01);
  EXPECT_NEAR(terrain.grid.height(crater.centre_m.x() + 2.0, crater.centre_m.y()),
              crater_profile(2.0, crater.diameter_m, crater.depth_m, crater.rim_height_m), 0.01);
  EXPECT_NEAR(terrain.grid.height(crater.centre_m.x(), crater.centre_m.y() - 8.0),
              crater_profile(8.0, crater.diameter_m, crater.depth_m, crater.rim_height_m), 0.002);
}

TEST(LunarTerrain, CratersAreAddedToTheLocalSurface) {
  // Hills are drawn before craters, so the same seed gives the same hills with and without
  // the crater: the difference is the crater alone, whatever the hill under it.
  LunarTerrainParameters p = flat_parameters(40.0);
  p.hills.count = 8;
  p.hills.radius_m = {15.0, 20.0};  // the whole map is hilly
  const LunarTerrain hills_only = generate_lunar_terrain(p);
  p.craters.count = 1;
  p.craters.diameter_m = {6.0, 6.0};
  const LunarTerrain with_crater = generate_lunar_terrain(p);
  ASSERT_EQ(with_crater.craters.size(), 1u);
  const CraterFeature& crater = with_crater.craters.front();
  EXPECT_GT(hills_only.grid.height(crater.centre_m.x(), crater.centre_m.y()), 0.5);  // it does sit on a hill
  const TerrainGrid& grid = with_crater.grid;
  int compared = 0;
  for (size_t row = 0; row < grid.rows(); ++row) {
    for (size_t col = 0; col < grid.cols(); ++col) {
      const double r_m = (grid.node_position(col, row) - crater.centre_m).norm();
      if (r_m > 3 * 0.5 * crater.diameter_m) continue;  // beyond, the ejecta fades out
      const double relief_m = grid.height_at_node(col, row) - hills_only.grid.height_at_node(col, row);
      ASSERT_NEAR(relief_m, crater_profile(r_m, crater.diameter_m, crater.depth_m, crater.rim_height_m), 1e-5);
      ++compared;
    }
  }
  EXPECT_GT(compared, 2000);
}

TEST(LunarTerrain, KeepClearAreasHaveNoCratersOrRocks) {
  LunarTerrainParameters p = flat_parameters(60.0);
  p.craters.count = 40;
  p.rocks.count = 600;
  const std::vector<std::pair<Eigen::Vector2d, double>> areas = {{{10.0, 10.0}, 5.0}, {{45.0, 40.0}, 4.0}};
  const auto features_inside = [&](const LunarTerrain& terrain) {
    int inside = 0;
    for (const auto& area : areas) {
      for (const auto& crater : terrain.craters)
        inside += (crater.centre_m - area.first).norm() < area.second + 0.5 * crater.diameter_m;
      for (const auto& rock : terrain.rocks)
        inside += (rock.centre_m - area.first).norm() < area.second + 0.5 * rock.diameter_m;
    }
    return inside;
  };
  // Without the areas this seed does put features there, so the check below means something.
  ASSERT_GT(features_inside(generate_lunar_terrain(p)), 5);

  p.keep_clear = areas;
  const LunarTerrain terrain = generate_lunar_terrain(p);
  EXPECT_EQ(terrain.craters.size(), 40u);  // still all placed, elsewhere
  EXPECT_EQ(terrain.rocks.size(), 600u);
  EXPECT_EQ(features_inside(terrain), 0);
  // On the ground: no bowl inside an area (only the gentle ejecta of craters outside) and
  // no boulder step between neighbouring nodes.
  const TerrainGrid& grid = terrain.grid;
  for (const auto& area : areas) {
    for (size_t row = 1; row < grid.rows(); ++row) {
      for (size_t col = 1; col < grid.cols(); ++col) {
        const auto inside = [&](size_t c, size_t r) {
          return (grid.node_position(c, r) - area.first).norm() < area.second;
        };
        if (!inside(col, row) || !inside(col - 1, row) || !inside(col, row - 1)) continue;
        EXPECT_GE(grid.height_at_node(col, row), 0.0f);
        EXPECT_LT(std::abs(grid.height_at_node(col, row) - grid.height_at_node(col - 1, row)), 0.01f);
        EXPECT_LT(std::abs(grid.height_at_node(col, row) - grid.height_at_node(col, row - 1)), 0.01f);
      }
    }
  }
}

TEST(LunarTerrain, FeaturesThatCannotBePlacedAreLeftOut) {
  LunarTerrainParameters p = flat_parameters(10.0);
  p.craters.count = 3;
  p.rocks.count = 5;
  p.keep_clear = {{{5.0, 5.0}, 20.0}};
  const LunarTerrain terrain = generate_lunar_terrain(p);
  EXPECT_TRUE(terrain.craters.empty());
  EXPECT_TRUE(terrain.rocks.empty());
  EXPECT_EQ(terrain.grid.elevation().cwiseAbs().maxCoeff(), 0.0f);
}

TEST(LunarTerrain, RocksStandUpByTheirHeight) {
  LunarTerrainParameters p = flat_parameters(20.0, 0.05);
  p.rocks.count = 20;
  p.rocks.diameter_m = {0.4, 0.6};
  const LunarTerrain terrain = generate_lunar_terrain(p);
  ASSERT_EQ(terrain.rocks.size(), 20u);
  int checked = 0;
  for (size_t i = 0; i < terrain.rocks.size(); ++i) {
    const RockFeature& rock = terrain.rocks[i];
    EXPECT_GE(rock.diameter_m, 0.4);
    EXPECT_LE(rock.diameter_m, 0.6);
    EXPECT_GE(rock.height_m / rock.diameter_m, 0.4);  // about half the diameter
    EXPECT_LE(rock.height_m / rock.diameter_m, 0.6);
    const bool alone = std::none_of(terrain.rocks.begin(), terrain.rocks.end(), [&](const RockFeature& other) {
      return &other != &rock &&
             (other.centre_m - rock.centre_m).norm() < 0.5 * (other.diameter_m + rock.diameter_m) + 0.1;
    });
    if (!alone) continue;
    ++checked;
    const double top_m = max_height_within(terrain.grid, rock.centre_m, 0.5 * rock.diameter_m);
    EXPECT_GE(top_m, 0.95 * rock.height_m);
    EXPECT_LE(top_m, rock.height_m + 1e-6);
    // The ground just beyond the boulder is untouched.
    EXPECT_EQ(terrain.grid.height(rock.centre_m.x() + 0.5 * rock.diameter_m + 0.06, rock.centre_m.y()), 0.0);
  }
  EXPECT_GE(checked, 10);
}

TEST(LunarTerrain, SizesFollowAPowerLawWithMoreSmallOnes) {
  LunarTerrainParameters p = flat_parameters(60.0, 0.5);
  p.rocks.count = 4000;
  p.rocks.diameter_m = {0.1, 0.6};
  p.craters.count = 2000;
  p.craters.diameter_m = {2.0, 12.0};
  const LunarTerrain terrain = generate_lunar_terrain(p);
  ASSERT_EQ(terrain.rocks.size(), 4000u);
  ASSERT_EQ(terrain.craters.size(), 2000u);
  const auto fraction_below = [](const auto& features, double diameter_m) {
    const auto count =
        std::count_if(features.begin(), features.end(), [&](const auto& f) { return f.diameter_m < diameter_m; });
    return static_cast<double>(count) / static_cast<double>(features.size());
  };
  // N(>D) ~ D^-2.5 for rocks: P(D < 0.2 | 0.1..0.6) = (0.1^-2.5 - 0.2^-2.5) / (0.1^-2.5 - 0.6^-2.5) = 0.833.
  EXPECT_NEAR(fraction_below(terrain.rocks, 0.2), 0.833, 0.03);
  // N(>D) ~ D^-2 for craters: P(D < 4 | 2..12) = (2^-2 - 4^-2) / (2^-2 - 12^-2) = 0.771.
  EXPECT_NEAR(fraction_below(terrain.craters, 4.0), 0.771, 0.03);
  for (const auto& rock : terrain.rocks) {
    EXPECT_GE(rock.diameter_m, 0.1);
    EXPECT_LE(rock.diameter_m, 0.6);
  }
  for (const auto& crater : terrain.craters) {
    EXPECT_GE(crater.diameter_m, 2.0);
    EXPECT_LE(crater.diameter_m, 12.0);
  }
}

TEST(LunarTerrain, HillsAreSmoothBumpsOfTheConfiguredHeight) {
  LunarTerrainParameters p = flat_parameters(60.0, 0.2);
  p.hills.count = 1;
  p.hills.height_m = {2.0, 2.0};
  p.hills.radius_m = {10.0, 10.0};
  const LunarTerrain terrain = generate_lunar_terrain(p);
  const TerrainGrid& grid = terrain.grid;
  Eigen::Index peak_row, peak_col;
  const double peak_m = grid.elevation().maxCoeff(&peak_row, &peak_col);
  EXPECT_NEAR(peak_m, 2.0, 0.01);
  const Eigen::Vector2d peak_position =
      grid.node_position(static_cast<size_t>(peak_col), static_cast<size_t>(peak_row));
  double steepest = 0;
  for (size_t row = 0; row + 1 < grid.rows(); ++row) {
    for (size_t col = 0; col + 1 < grid.cols(); ++col) {
      const double z = grid.height_at_node(col, row);
      steepest = std::max({steepest, std::abs(grid.height_at_node(col + 1, row) - z) / grid.resolution_m(),
                           std::abs(grid.height_at_node(col, row + 1) - z) / grid.resolution_m()});
      if ((grid.node_position(col, row) - peak_position).norm() > 10.5) {
        EXPECT_EQ(z, 0.0);
      }
    }
  }
  // A smooth bump 2 m high over a 10 m radius: slopes of a few tenths, no steps.
  EXPECT_GT(steepest, 0.2);
  EXPECT_LT(steepest, 0.4);
}

TEST(LunarTerrain, RoughnessHasTheConfiguredRmsAndWavelength) {
  LunarTerrainParameters p = flat_parameters(30.0);
  p.roughness = {0.02, 1.0};
  const LunarTerrain terrain = generate_lunar_terrain(p);
  const Layer& z = terrain.grid.elevation();
  const double mean_m = z.cast<double>().mean();
  const double rms_m = std::sqrt((z.cast<double>().array() - mean_m).square().mean());
  EXPECT_NEAR(mean_m, 0.0, 1e-4);
  EXPECT_NEAR(rms_m, 0.02, 0.02 * 0.01);

  // Correlation of heights lag nodes apart along x: high at one cell (smooth, not white
  // noise), gone at three wavelengths (nothing longer than wavelength_m).
  const auto correlation = [&](Eigen::Index lag) {
    const Eigen::Index cols = z.cols() - lag;
    const Eigen::ArrayXXd a = z.leftCols(cols).cast<double>().array() - mean_m;
    const Eigen::ArrayXXd b = z.rightCols(cols).cast<double>().array() - mean_m;
    return (a * b).mean() / (rms_m * rms_m);
  };
  EXPECT_GT(correlation(1), 0.6);
  EXPECT_LT(std::abs(correlation(30)), 0.15);

  // The amplitude scales the same field.
  p.roughness.amplitude_m = 0.04;
  const LunarTerrain doubled = generate_lunar_terrain(p);
  EXPECT_TRUE(doubled.grid.elevation().isApprox(2.0f * z, 1e-6f));
}

void expect_invalid(const LunarTerrainParameters& p, const std::string& expected_in_message) {
  try {
    generate_lunar_terrain(p);
    ADD_FAILURE() << "no exception; expected one naming " << expected_in_message;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(expected_in_message), std::string::npos) << error.what();
  }
}

TEST(LunarTerrain, InvalidParametersThrowNamingTheParameter) {
  const LunarTerrainParameters good = flat_parameters(10.0);
  const auto with = [&](auto change) {
    LunarTerrainParameters p = good;
    change(p);
    return p;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(with([](auto& p) { p.resolution_m = 0; }), "terrain.resolution_m");
  expect_invalid(with([&](auto& p) { p.resolution_m = nan; }), "terrain.resolution_m");
  expect_invalid(with([](auto& p) { p.resolution_m = 1e-6; }), "terrain.resolution_m");  // 1e14 nodes
  expect_invalid(with([](auto& p) { p.size_m.x() = 0; }), "terrain.size_m");
  expect_invalid(with([](auto& p) { p.size_m.y() = -5; }), "terrain.size_m");
  expect_invalid(with([](auto& p) { p.size_m = {0.01, 0.01}; }), "terrain.size_m");
  expect_invalid(with([](auto& p) { p.hills.count = -1; }), "terrain.hills.count");
  expect_invalid(with([](auto& p) { p.hills.height_m = {3, 1}; }), "terrain.hills.height_m: min 3 > max 1");
  expect_invalid(with([](auto& p) { p.hills.radius_m = {0, 5}; }), "terrain.hills.radius_m");
  expect_invalid(with([](auto& p) { p.craters.count = -2; }), "terrain.craters.count");
  expect_invalid(with([](auto& p) { p.craters.diameter_m = {5, 2}; }), "terrain.craters.diameter_m: min 5 > max 2");
  expect_invalid(with([](auto& p) { p.craters.depth_to_diameter = -0.1; }), "terrain.craters.depth_to_diameter");
  expect_invalid(with([](auto& p) { p.craters.rim_height_to_diameter = -0.01; }),
                 "terrain.craters.rim_height_to_diameter");
  expect_invalid(with([](auto& p) { p.rocks.count = -1; }), "terrain.rocks.count");
  expect_invalid(with([](auto& p) { p.rocks.diameter_m = {0.6, 0.1}; }), "terrain.rocks.diameter_m");
  expect_invalid(with([](auto& p) { p.rocks.diameter_m = {-0.1, 0.5}; }), "terrain.rocks.diameter_m");
  expect_invalid(with([&](auto& p) { p.rocks.diameter_m = {0.1, nan}; }), "terrain.rocks.diameter_m");
  expect_invalid(with([](auto& p) { p.roughness.amplitude_m = -0.01; }), "terrain.roughness.amplitude_m");
  expect_invalid(with([](auto& p) { p.roughness.wavelength_m = 0; }), "terrain.roughness.wavelength_m");
  expect_invalid(with([](auto& p) {
                   p.keep_clear = {{{1.0, 1.0}, 2.0}, {{2.0, 2.0}, -1.0}};
                 }),
                 "terrain.keep_clear[1].radius_m");
  EXPECT_NO_THROW(generate_lunar_terrain(good));
}

}  // namespace
}  // namespace rtgnav::terrain
