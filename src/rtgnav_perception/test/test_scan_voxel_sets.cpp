// ScanVoxelSets against OctoMap itself: the same voxel sets as computeDiscreteUpdate(), and
// the same tree, node by node, as insertPointCloud(..., discretize=true), its one-walk
// updates of voxels already in the tree included.
#include "scan_voxel_sets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

namespace rtgnav::perception {
namespace {

using Key = std::tuple<unsigned, unsigned, unsigned>;

std::set<Key> as_set(const octomap::KeySet& keys) {
  std::set<Key> out;
  for (const auto& k : keys) out.emplace(k[0], k[1], k[2]);
  return out;
}

std::set<Key> as_set(const std::vector<octomap::OcTreeKey>& keys) {
  std::set<Key> out;
  for (const auto& k : keys) out.emplace(k[0], k[1], k[2]);
  EXPECT_EQ(out.size(), keys.size()) << "a key listed twice";
  return out;
}

// A LiDAR-like scan of a wavy ground from `origin`: rings of rays, some returns beyond
// 20 m, some in one voxel (a dense patch next to the sensor), one in the sensor's.
octomap::Pointcloud wavy_ground_scan(const octomap::point3d& origin, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> jitter(-0.02f, 0.02f);
  octomap::Pointcloud scan;
  for (int ring = 0; ring < 12; ++ring) {
    const double range = 1.0 + 2.2 * ring;  // 1 .. 25 m: the outer rings beyond 20 m
    for (int i = 0; i < 180; ++i) {
      const double a = 2 * M_PI * i / 180;
      const float x = origin.x() + float(range * std::cos(a)) + jitter(random);
      const float y = origin.y() + float(range * std::sin(a)) + jitter(random);
      const float z = float(0.3 * std::sin(0.7 * x) * std::cos(0.4 * y)) + jitter(random);
      scan.push_back(x, y, z);
    }
  }
  for (int i = 0; i < 50; ++i) scan.push_back(origin.x() + 0.5f + jitter(random), origin.y(), -0.5f);
  scan.push_back(origin);
  return scan;
}

// Every node, inner ones included, in the same place with the same log-odds.
void expect_same_tree(const octomap::OcTree& expected, const octomap::OcTree& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  auto e = expected.begin_tree(), a = actual.begin_tree();
  size_t nodes = 0;
  for (; e != expected.end_tree() && a != actual.end_tree(); ++e, ++a, ++nodes) {
    ASSERT_EQ(e.getKey(), a.getKey()) << "node " << nodes;
    ASSERT_EQ(e.getDepth(), a.getDepth()) << "node " << nodes;
    ASSERT_EQ(e->getLogOdds(), a->getLogOdds()) << "node " << nodes;  // bit for bit
  }
  EXPECT_TRUE(e == expected.end_tree() && a == actual.end_tree());
  EXPECT_EQ(nodes, expected.size());
}

class ScanVoxelSetsTest : public ::testing::TestWithParam<bool> {};

TEST_P(ScanVoxelSetsTest, SameVoxelsAndSameTreeAsOctoMap) {
  const bool lazy_eval = GetParam();
  const double max_range_m = 20.0;
  octomap::OcTree reference(0.1), tree(0.1);
  ScanVoxelSets insertion;
  // Seven scans from two places: voxels seen again reach their clamping thresholds (a leaf
  // at one is left as it is), and after the fifth both trees are pruned, so that later
  // updates meet coarse leaves.
  const octomap::point3d origins[] = {{0.05f, 0.0f, 1.2f}, {3.3f, -1.7f, 1.25f}, {0.05f, 0.0f, 1.2f}, {3.3f, -1.7f, 1.25f},
                                      {0.05f, 0.0f, 1.2f}, {6.0f, 2.0f, 1.1f},     {0.05f, 0.0f, 1.2f}};
  unsigned seed = 1;
  size_t at_threshold = 0;
  for (const auto& origin : origins) {
    if (seed == 6) {
      reference.prune();
      tree.prune();
    }
    const auto scan = wavy_ground_scan(origin, seed++);
    octomap::KeySet free_cells, occupied_cells;
    reference.computeDiscreteUpdate(scan, origin, free_cells, occupied_cells, max_range_m);
    reference.insertPointCloud(scan, origin, max_range_m, lazy_eval, /*discretize=*/true);
    insertion.insert(tree, scan, origin, max_range_m, lazy_eval);
    ASSERT_FALSE(insertion.fell_back());
    EXPECT_GT(free_cells.size(), 10000u);  // the scan is not trivial
    const std::set<Key> occupied = as_set(insertion.occupied_keys());
    std::set<Key> free;
    for (const Key& key : as_set(insertion.ray_keys())) {
      if (occupied.count(key) == 0) free.insert(key);
    }
    EXPECT_EQ(as_set(free_cells), free);
    EXPECT_EQ(as_set(occupied_cells), occupied);
    expect_same_tree(reference, tree);
  }
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    at_threshold += it->getLogOdds() <= tree.getClampingThresMinLog() || it->getLogOdds() >= tree.getClampingThresMaxLog();
  }
  EXPECT_GT(at_threshold, 1000u);
}

TEST_P(ScanVoxelSetsTest, NoRangeLimitAndAFarScanFallBackToOctoMapWithTheSameTree) {
  const bool lazy_eval = GetParam();
  octomap::OcTree reference(0.1), tree(0.1);
  ScanVoxelSets insertion;
  const octomap::point3d origin(0, 0, 1);
  // max_range < 0: every return is a hit, the 25 m rings included.
  auto scan = wavy_ground_scan(origin, 7);
  reference.insertPointCloud(scan, origin, -1, lazy_eval, true);
  insertion.insert(tree, scan, origin, -1, lazy_eval);
  EXPECT_FALSE(insertion.fell_back());
  expect_same_tree(reference, tree);

  // Returns 2 km apart: a key box of 4 10^10 voxels, over the bit grids' bound.
  octomap::Pointcloud far;
  far.push_back(-1000, -1000, 0);
  far.push_back(1000, 1000, 0);
  far.push_back(1, 1, 0);
  reference.insertPointCloud(far, origin, 20, lazy_eval, true);
  insertion.insert(tree, far, origin, 20, lazy_eval);
  EXPECT_TRUE(insertion.fell_back());
  expect_same_tree(reference, tree);

  // And back on the bit grids after the fallback.
  scan = wavy_ground_scan(octomap::point3d(2, 2, 1), 8);
  reference.insertPointCloud(scan, octomap::point3d(2, 2, 1), 20, lazy_eval, true);
  insertion.insert(tree, scan, octomap::point3d(2, 2, 1), 20, lazy_eval);
  EXPECT_FALSE(insertion.fell_back());
  expect_same_tree(reference, tree);
}

TEST_P(ScanVoxelSetsTest, AnEmptyScanChangesNothing) {
  octomap::OcTree tree(0.1);
  ScanVoxelSets insertion;
  insertion.insert(tree, octomap::Pointcloud(), octomap::point3d(0, 0, 1), 20, GetParam());
  EXPECT_EQ(tree.size(), 0u);
  EXPECT_TRUE(insertion.ray_keys().empty());
  EXPECT_TRUE(insertion.occupied_keys().empty());
}

INSTANTIATE_TEST_SUITE_P(LazyAndNot, ScanVoxelSetsTest, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? std::string("lazy") : std::string("eager"); });

TEST(KeyBitGrid, KeysInAndOutsideTheBoxAndClearing) {
  KeyBitGrid grid;
  grid.reshape({10, 20, 30}, {12, 25, 31});
  const octomap::OcTreeKey inside(11, 22, 31), corner(12, 25, 31), outside(13, 22, 31), below(9, 20, 30);
  std::vector<octomap::OcTreeKey> added;
  for (const auto& k : {inside, corner, outside, below}) {
    EXPECT_FALSE(grid.contains(k));
    EXPECT_TRUE(grid.insert(k));
    EXPECT_FALSE(grid.insert(k));
    EXPECT_TRUE(grid.contains(k));
    added.push_back(k);
  }
  EXPECT_FALSE(grid.contains(octomap::OcTreeKey(11, 22, 30)));  // a neighbour of `inside`
  grid.clear(added);
  for (const auto& k : added) EXPECT_FALSE(grid.contains(k));
  // A larger box after clearing starts empty.
  grid.reshape({0, 0, 0}, {99, 99, 99});
  for (const auto& k : added) EXPECT_FALSE(grid.contains(k));
}

}  // namespace
}  // namespace rtgnav::perception
