// A lunar terrain generator from the scenario's `terrain:` section: smooth hills, craters
// with bowl, rim and ejecta profiles, boulders with a size distribution, and fractal
// small-scale roughness. Seeded: the same parameters and seed give the same heights bit
// for bit (one std::mt19937_64 stream, drawn in a fixed order: hills, craters, rocks,
// roughness; no platform-dependent distributions).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::terrain {

struct Range {
  double min = 0, max = 0;
};

struct LunarTerrainParameters {
  Eigen::Vector2d size_m{60.0, 60.0};
  Eigen::Vector2d origin_m{0.0, 0.0};
  double resolution_m = 0.1;
  uint64_t seed = 1;
  // Smooth bumps h (1 - (r/R)^2)^3 of uniform random height h and radius R, centred
  // anywhere in the map.
  struct Hills {
    int count = 4;
    Range height_m{1.0, 4.0};
    Range radius_m{8.0, 20.0};
  } hills;
  // crater_profile added to the surface (overlapping craters superpose), wholly inside the
  // map, the ejecta faded to zero between 3 and 5 rim radii.
  struct Craters {
    int count = 10;
    Range diameter_m{2.0, 12.0};  // power law N(>D) ~ D^-2 within the range (more small ones)
    double depth_to_diameter = 0.2;        // fresh small craters: ~0.2 (Pike 1977)
    double rim_height_to_diameter = 0.04;  // ~0.036-0.04
  } craters;
  // Boulders: half-ellipsoids 0.4-0.6 of their diameter high, standing on the surface.
  struct Rocks {
    int count = 150;
    Range diameter_m{0.1, 0.6};  // sizes follow a power law N(>D) ~ D^-2.5 (more small ones), within the range
  } rocks;
  // Fractal value noise: octaves from wavelength_m down to two grid cells, each with half
  // the wavelength and half the amplitude of the one before.
  struct Roughness {
    double amplitude_m = 0.02;  // RMS height of the noise over the grid (0: none)
    double wavelength_m = 1.0;  // the longest wavelength of the fractal noise
  } roughness;
  // Areas kept free of craters and rocks (e.g. the start and goal), centre and radius: no
  // rock footprint and no crater out to 1.5 rim radii overlaps one. A feature that finds
  // no free place in 200 random tries is left out (see LunarTerrain's lists).
  std::vector<std::pair<Eigen::Vector2d, double>> keep_clear;
};

// What the generator placed, for tests and for the simulator (boulders are obstacles).
struct CraterFeature {
  Eigen::Vector2d centre_m;
  double diameter_m, depth_m, rim_height_m;
};
struct RockFeature {
  Eigen::Vector2d centre_m;
  double diameter_m, height_m;
};
struct LunarTerrain {
  TerrainGrid grid;
  std::vector<CraterFeature> craters;
  std::vector<RockFeature> rocks;
};

// Throws std::invalid_argument naming the parameter out of range by its scenario key
// (e.g. "terrain.craters.diameter_m: min 5 > max 2").
LunarTerrain generate_lunar_terrain(const LunarTerrainParameters& parameters);

// The radial profile of one crater of diameter D relative to the surrounding surface,
// at distance r from its centre: inside the rim radius R = D/2 a parabolic bowl from the
// floor at h_r - d (d: depth from rim crest to floor, the usual depth/diameter ratio) up
// to the rim crest h_r at R; outside, ejecta decaying as h_r (R/r)^3.
double crater_profile(double r_m, double diameter_m, double depth_m, double rim_height_m);

}  // namespace rtgnav::terrain
