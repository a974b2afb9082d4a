#include "scan_voxel_sets.hpp"

#include <algorithm>
#include <limits>

namespace rtgnav::perception {

void KeyBitGrid::reshape(const std::array<unsigned, 3>& lo, const std::array<unsigned, 3>& hi) {
  lo_ = lo;
  uint64_t voxels = 1;
  for (int i = 0; i < 3; ++i) {
    size_[i] = hi[i] >= lo[i] ? hi[i] - lo[i] + 1 : 0;
    voxels *= size_[i];
  }
  // Every word is zero here (clear() undid what insert() set): growing only appends zeros.
  words_.resize((voxels + 63) / 64, 0);
  outside_.clear();
}

int64_t KeyBitGrid::bit_of(const octomap::OcTreeKey& key) const {
  uint64_t bit = 0;
  for (int i = 0; i < 3; ++i) {
    if (key[i] < lo_[i] || key[i] - lo_[i] >= size_[i]) return -1;
    bit = bit * size_[i] + (key[i] - lo_[i]);
  }
  return int64_t(bit);
}

bool KeyBitGrid::insert(const octomap::OcTreeKey& key) {
  const int64_t bit = bit_of(key);
  if (bit < 0) return outside_.insert(key).second;
  uint64_t& word = words_[size_t(bit) / 64];
  const uint64_t mask = uint64_t(1) << (bit % 64);
  if (word & mask) return false;
  word |= mask;
  return true;
}

bool KeyBitGrid::contains(const octomap::OcTreeKey& key) const {
  const int64_t bit = bit_of(key);
  if (bit < 0) return outside_.count(key) != 0;
  return (words_[size_t(bit) / 64] >> (bit % 64)) & 1;
}

void KeyBitGrid::clear(const std::vector<octomap::OcTreeKey>& keys) {
  for (const auto& key : keys) {
    const int64_t bit = bit_of(key);
    if (bit >= 0) words_[size_t(bit) / 64] = 0;
  }
  outside_.clear();
}

namespace {

// updateNode(key, log_odds_update, /*lazy_eval=*/true) in one walk down the tree where the
// voxel's leaf is there already: updateNode walks twice, first searching for a leaf at its
// clamping threshold (to return early), then down to the same leaf to update it; with the
// leaf found, the first walk's test and updateNodeLogOdds here do what the two would. A
// voxel not in the tree yet (or under a pruned leaf), and a tree that tracks its changes,
// take updateNode itself.
void update_lazily(octomap::OcTree& tree, const octomap::OcTreeKey& key, float log_odds_update) {
  octomap::OcTreeNode* node = tree.getRoot();
  if (node != nullptr && !tree.isChangeDetectionEnabled()) {
    for (int level = int(tree.getTreeDepth()) - 1; level >= 0 && node != nullptr; --level) {
      const unsigned child = octomap::computeChildIdx(key, level);
      node = tree.nodeChildExists(node, child) ? tree.getNodeChild(node, child) : nullptr;
    }
    if (node != nullptr) {
      const bool at_threshold = (log_odds_update >= 0 && node->getLogOdds() >= tree.getClampingThresMaxLog()) ||
                                (log_odds_update <= 0 && node->getLogOdds() <= tree.getClampingThresMinLog());
      if (!at_threshold) tree.updateNodeLogOdds(node, log_odds_update);
      return;
    }
  }
  tree.updateNode(key, log_odds_update, /*lazy_eval=*/true);
}

}  // namespace

void ScanVoxelSets::insert(octomap::OcTree& tree, const octomap::Pointcloud& scan, const octomap::point3d& origin,
                           double max_range_m, bool lazy_eval) {
  ray_keys_.clear();
  occupied_.clear();
  endpoint_keys_.clear();
  fell_back_ = false;

  // The key box of the endpoints and the origin; every ray lies within it, give or take
  // the voxel a ray may step past its end (KeyBitGrid keeps such keys aside).
  std::array<unsigned, 3> lo{}, hi{};
  lo.fill(std::numeric_limits<octomap::key_type>::max());
  auto widen = [&](const octomap::OcTreeKey& key) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min<unsigned>(lo[i], key[i]);
      hi[i] = std::max<unsigned>(hi[i], key[i]);
    }
  };
  endpoint_keys_.reserve(scan.size());
  for (size_t i = 0; i < scan.size(); ++i) {
    endpoint_keys_.push_back(tree.coordToKey(scan[i]));  // unchecked, as computeDiscreteUpdate()
    widen(endpoint_keys_.back());
  }
  octomap::OcTreeKey origin_key;
  if (tree.coordToKeyChecked(origin, origin_key)) widen(origin_key);
  uint64_t voxels = 1;
  for (int i = 0; i < 3; ++i) {
    lo[i] = lo[i] > 0 ? lo[i] - 1 : 0;
    hi[i] = std::min<unsigned>(hi[i] + 1, std::numeric_limits<octomap::key_type>::max());
    voxels *= hi[i] >= lo[i] ? hi[i] - lo[i] + 1 : 0;
  }
  if (voxels > kMaxBoxVoxels) {
    fell_back_ = true;
    tree.insertPointCloud(scan, origin, max_range_m, lazy_eval, /*discretize=*/true);
    return;
  }
  endpoints_seen_.reshape(lo, hi);
  ray_seen_.reshape(lo, hi);
  occupied_seen_.reshape(lo, hi);

  auto add_ray = [&](const octomap::point3d& end) {
    if (!tree.computeRayKeys(origin, end, ray_)) return;
    for (const auto& key : ray_) {
      if (ray_seen_.insert(key)) ray_keys_.push_back(key);
    }
  };
  // computeDiscreteUpdate() then computeUpdate(), their expressions and types kept so that
  // every comparison comes out as theirs.
  for (const auto& endpoint : endpoint_keys_) {
    if (!endpoints_seen_.insert(endpoint)) continue;
    const octomap::point3d p = tree.keyToCoord(endpoint);
    if ((max_range_m < 0.0) || ((p - origin).norm() <= max_range_m)) {
      add_ray(p);
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key) && occupied_seen_.insert(key)) occupied_.push_back(key);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      add_ray(origin + direction * float(max_range_m));
    }
  }

  // Each voxel once, a ray's voxel free unless an endpoint is in it: the order of the
  // updates does not change the tree.
  for (const auto& key : ray_keys_) {
    if (occupied_seen_.contains(key)) continue;
    if (lazy_eval) {
      update_lazily(tree, key, tree.getProbMissLog());
    } else {
      tree.updateNode(key, false, false);
    }
  }
  for (const auto& key : occupied_) {
    if (lazy_eval) {
      update_lazily(tree, key, tree.getProbHitLog());
    } else {
      tree.updateNode(key, true, false);
    }
  }
  endpoints_seen_.clear(endpoint_keys_);  // duplicates clear the same word again
  ray_seen_.clear(ray_keys_);
  occupied_seen_.clear(occupied_);
}

}  // namespace rtgnav::perception
