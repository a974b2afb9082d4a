// One scan's insertion into an OcTree, the same as OctoMap's own
// OcTree::insertPointCloud(scan, origin, max_range, lazy_eval, /*discretize=*/true), with the
// voxels it touches deduplicated on bit grids instead of OctoMap's hash sets.
//
// Why: OctoMap inserts each ray voxel by voxel into a KeySet, most of them in it already
// (a scan's rays cross the same voxels near the sensor); the hashing was 60 % of the
// insertion's time and 5.5 % of the whole lunar_paper mission's main thread
// (docs/mission_speed.md). And a lazy update of a voxel already in the tree walks down to
// it once, not twice as updateNode.
// Private to the perception library: it includes OctoMap.
#pragma once

#include <octomap/OcTree.h>

#include <array>
#include <cstdint>
#include <vector>

namespace rtgnav::perception {

// Set membership for the keys of a box, a bit per voxel; keys outside the box (a ray can
// step one voxel past its end's) go to a hash set. Cleared by the keys that were added, so
// a scan costs what it touches, not the box's volume.
class KeyBitGrid {
 public:
  // Empties the grid and spans [lo, hi] per axis.
  void reshape(const std::array<unsigned, 3>& lo, const std::array<unsigned, 3>& hi);
  // Adds `key`: true when it was not in yet.
  bool insert(const octomap::OcTreeKey& key);
  bool contains(const octomap::OcTreeKey& key) const;
  // Removes `keys`, which must hold every key added since the last reshape().
  void clear(const std::vector<octomap::OcTreeKey>& keys);

 private:
  // The bit of an in-box key, or -1.
  int64_t bit_of(const octomap::OcTreeKey& key) const;

  std::array<unsigned, 3> lo_{}, size_{};
  std::vector<uint64_t> words_;
  octomap::KeySet outside_;
};

class ScanVoxelSets {
 public:
  // Key boxes of more voxels than this (16 MiB a grid) go through OctoMap's own insertion.
  static constexpr uint64_t kMaxBoxVoxels = uint64_t(1) << 27;

  // Inserts `scan` (map-frame points) seen from `origin`: endpoints deduplicated by voxel and
  // moved to its centre, each ray's voxels before the endpoint free, endpoints within
  // max_range_m (< 0: any) occupied, rays beyond it cut at max_range_m and free only,
  // occupied winning over free; then every free voxel updated as a miss, every occupied one
  // as a hit (lazy_eval: in one walk where the voxel is in the tree already).
  void insert(octomap::OcTree& tree, const octomap::Pointcloud& scan, const octomap::point3d& origin,
              double max_range_m, bool lazy_eval);

  // What the last insert() found (empty after a fallback): every voxel a ray crossed, each
  // once (those also in occupied_keys() were updated as hits, the others as misses), and the
  // occupied voxels, in the order they were updated.
  const std::vector<octomap::OcTreeKey>& ray_keys() const { return ray_keys_; }
  const std::vector<octomap::OcTreeKey>& occupied_keys() const { return occupied_; }
  // Whether the last insert() fell back to OctoMap's own (a key box over kMaxBoxVoxels).
  bool fell_back() const { return fell_back_; }

 private:
  KeyBitGrid endpoints_seen_, ray_seen_, occupied_seen_;
  std::vector<octomap::OcTreeKey> endpoint_keys_, ray_keys_, occupied_;
  octomap::KeyRay ray_;
  bool fell_back_ = false;
};

}  // namespace rtgnav::perception
