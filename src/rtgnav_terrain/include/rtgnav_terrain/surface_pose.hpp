// The SE(2) -> SE(3) mapping the simulator, the planner and the NMPC share: how the rover
// sits on the terrain at (x, y, psi), and how risky the ground under it is, each with its
// gradient with respect to (x, y, psi) — as in Xu et al.'s uneven-terrain planner, from a
// plane fitted over the rover's footprint.
//
// Heights h_k are sampled at footprint points p_k = (x, y) + R(psi) (u_k, w_k) on a
// symmetric grid (u along the heading, w to the left), and the plane
//   h = c + alpha u + beta w
// is fitted by least squares; on a symmetric grid that is alpha = sum u_k h_k / sum u_k^2,
// beta = sum w_k h_k / sum w_k^2, c = mean h_k. From it:
//   pitch  phi = atan(alpha)               (paper's phi: positive climbing along the heading)
//   roll       = atan(beta / sqrt(1 + alpha^2))   (ROS: about body x, positive left side up)
//   attitude xi = atan(sqrt(alpha^2 + beta^2))    (angle between global z and the normal)
//   normal n = (-grad h, 1) / sqrt(1 + |grad h|^2)
// xi has a cone point on flat ground (alpha = beta = 0): its gradient there is 0, and the
// power model only ever uses it through cos(xi), which is smooth.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "rtgnav_terrain/terrain_grid.hpp"

namespace rtgnav::terrain {

struct FootprintSampling {
  double length_m = 1.2;  // along the heading
  double width_m = 2.0;   // across it
  int samples_along = 5;
  int samples_across = 7;
};

using PoseGradient = Eigen::Vector3d;  // d/dx, d/dy, d/dpsi

struct SurfacePose {
  double height_m = 0;        // the fitted plane under the rover's centre
  double pitch_rad = 0;       // phi
  double roll_rad = 0;
  double attitude_rad = 0;    // xi
  double slope_along = 0;     // alpha = dh/du
  double slope_across = 0;    // beta = dh/dw
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body (x heading on the plane, z normal) in global
  PoseGradient d_height, d_pitch, d_roll, d_attitude;
  Eigen::Matrix3d d_normal = Eigen::Matrix3d::Zero();  // columns: dn/dx, dn/dy, dn/dpsi
};

// What a body orientation (x forward, z up; SurfacePose::orientation, an odometry pose)
// says of the SE(2) state and the terrain angles: the projected heading, the pitch of the
// body x axis above the horizontal and the attitude (tilt of body z from the vertical) —
// SurfacePose's psi, pitch_rad and attitude_rad for a rover sitting on the surface.
struct BodyAngles {
  double yaw_rad = 0, pitch_rad = 0, attitude_rad = 0;
};
BodyAngles body_angles(const Eigen::Quaterniond& orientation);

struct SurfaceRisk {
  double slope_rad = 0;     // xi
  double roughness_m = 0;   // RMS residual of the plane fit over the footprint
  double step_m = 0;        // highest minus lowest residual: a step under the rover
  PoseGradient d_slope, d_roughness, d_step;
};

class SurfaceMapper {
 public:
  SurfaceMapper(const TerrainGrid& grid, const FootprintSampling& footprint = {});
  SurfacePose pose(double x_m, double y_m, double psi_rad) const;
  SurfaceRisk risk(double x_m, double y_m, double psi_rad) const;
  // Both from one plane fit (the fit is most of their cost): for callers that need both.
  std::pair<SurfacePose, SurfaceRisk> pose_and_risk(double x_m, double y_m, double psi_rad) const;
  const FootprintSampling& footprint() const { return footprint_; }

 private:
  struct Fit;
  Fit fit(double x_m, double y_m, double psi_rad) const;
  SurfacePose pose_from(const Fit& f, double psi_rad) const;
  SurfaceRisk risk_from(const Fit& f) const;

  const TerrainGrid& grid_;
  const Layer& elevation_;
  FootprintSampling footprint_;
  std::vector<Eigen::Vector2d> offsets_;  // (u_k, w_k)
  double sum_u2_ = 0, sum_w2_ = 0;
};

}  // namespace rtgnav::terrain
