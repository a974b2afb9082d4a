#include "rtgnav_terrain/surface_pose.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rtgnav::terrain {

// The plane fit at one pose, with the gradients of everything derived from it.
struct SurfaceMapper::Fit {
  std::vector<double> heights;               // h_k
  std::vector<PoseGradient> d_heights;       // dh_k/d(x, y, psi)
  double alpha = 0, beta = 0, c = 0;
  PoseGradient d_alpha = PoseGradient::Zero(), d_beta = PoseGradient::Zero(), d_c = PoseGradient::Zero();
};

SurfaceMapper::SurfaceMapper(const TerrainGrid& grid, const FootprintSampling& footprint)
    : grid_(grid), elevation_(grid.elevation()), footprint_(footprint) {
  if (footprint.samples_along < 2 || footprint.samples_across < 2 || !(footprint.length_m > 0) ||
      !(footprint.width_m > 0)) {
    throw std::invalid_argument("footprint: needs length_m, width_m > 0 and at least 2 x 2 samples");
  }
  // A symmetric grid over the footprint: sum u = sum w = sum u w = 0, so the fit decouples.
  for (int i = 0; i < footprint.samples_along; ++i) {
    for (int j = 0; j < footprint.samples_across; ++j) {
      const double u = footprint.length_m * (static_cast<double>(i) / (footprint.samples_along - 1) - 0.5);
      const double w = footprint.width_m * (static_cast<double>(j) / (footprint.samples_across - 1) - 0.5);
      offsets_.emplace_back(u, w);
      sum_u2_ += u * u;
      sum_w2_ += w * w;
    }
  }
}

SurfaceMapper::Fit SurfaceMapper::fit(double x_m, double y_m, double psi_rad) const {
  const double cos_psi = std::cos(psi_rad), sin_psi = std::sin(psi_rad);
  const double count = static_cast<double>(offsets_.size());
  Fit f;
  f.heights.reserve(offsets_.size());
  f.d_heights.reserve(offsets_.size());
  for (const Eigen::Vector2d& q : offsets_) {
    const double u = q.x(), w = q.y();
    const HeightSample s = grid_.sample(elevation_, x_m + u * cos_psi - w * sin_psi, y_m + u * sin_psi + w * cos_psi);
    // dp/dpsi = R'(psi) q
    const double dpx_dpsi = -u * sin_psi - w * cos_psi, dpy_dpsi = u * cos_psi - w * sin_psi;
    const PoseGradient dh(s.dh_dx, s.dh_dy, s.dh_dx * dpx_dpsi + s.dh_dy * dpy_dpsi);
    f.heights.push_back(s.height_m);
    f.d_heights.push_back(dh);
    f.alpha += u * s.height_m / sum_u2_;
    f.beta += w * s.height_m / sum_w2_;
    f.c += s.height_m / count;
    f.d_alpha += u * dh / sum_u2_;
    f.d_beta += w * dh / sum_w2_;
    f.d_c += dh / count;
  }
  return f;
}

SurfacePose SurfaceMapper::pose(double x_m, double y_m, double psi_rad) const {
  return pose_from(fit(x_m, y_m, psi_rad), psi_rad);
}

SurfaceRisk SurfaceMapper::risk(double x_m, double y_m, double psi_rad) const {
  return risk_from(fit(x_m, y_m, psi_rad));
}

std::pair<SurfacePose, SurfaceRisk> SurfaceMapper::pose_and_risk(double x_m, double y_m, double psi_rad) const {
  const Fit f = fit(x_m, y_m, psi_rad);
  return {pose_from(f, psi_rad), risk_from(f)};
}

SurfacePose SurfaceMapper::pose_from(const Fit& f, double psi_rad) const {
  const double a = f.alpha, b = f.beta;
  SurfacePose p;
  p.height_m = f.c;
  p.d_height = f.d_c;
  p.slope_along = a;
  p.slope_across = b;

  p.pitch_rad = std::atan(a);
  p.d_pitch = f.d_alpha / (1 + a * a);

  const double t = std::sqrt(1 + a * a);  // |(1, alpha)|: the heading's tangent on the plane
  p.roll_rad = std::atan(b / t);
  const PoseGradient d_t = a * f.d_alpha / t;
  p.d_roll = (f.d_beta * t - b * d_t) / (t * t + b * b);

  const double s = std::hypot(a, b);
  p.attitude_rad = std::atan(s);
  p.d_attitude = s > 0 ? PoseGradient((a * f.d_alpha + b * f.d_beta) / (s * (1 + s * s))) : PoseGradient::Zero();

  // Global gradient of the plane: alpha along the heading d, beta along its left l.
  const double cos_psi = std::cos(psi_rad), sin_psi = std::sin(psi_rad);
  const Eigen::Vector2d g(a * cos_psi - b * sin_psi, a * sin_psi + b * cos_psi);
  Eigen::Matrix<double, 2, 3> d_g;
  d_g.row(0) = cos_psi * f.d_alpha.transpose() - sin_psi * f.d_beta.transpose();
  d_g.row(1) = sin_psi * f.d_alpha.transpose() + cos_psi * f.d_beta.transpose();
  d_g(0, 2) += -a * sin_psi - b * cos_psi;  // the heading's own rotation
  d_g(1, 2) += a * cos_psi - b * sin_psi;
  const double norm = std::sqrt(1 + g.squaredNorm());
  p.normal = Eigen::Vector3d(-g.x(), -g.y(), 1) / norm;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d_raw(-d_g(0, k), -d_g(1, k), 0);
    const double d_norm = g.dot(d_g.col(k)) / norm;
    p.d_normal.col(k) = d_raw / norm - p.normal * d_norm / norm;
  }

  // Body axes: x along the heading on the plane, z the normal, y = z x x.
  const Eigen::Vector3d body_x = Eigen::Vector3d(cos_psi, sin_psi, a).normalized();
  const Eigen::Vector3d body_y = p.normal.cross(body_x);
  Eigen::Matrix3d rotation;
  rotation << body_x, body_y, p.normal;
  p.orientation = Eigen::Quaterniond(rotation).normalized();
  return p;
}

BodyAngles body_angles(const Eigen::Quaterniond& orientation) {
  const Eigen::Matrix3d R = orientation.normalized().toRotationMatrix();
  return {std::atan2(R(1, 0), R(0, 0)), std::asin(std::clamp(R(2, 0), -1.0, 1.0)),
          std::acos(std::clamp(R(2, 2), -1.0, 1.0))};
}

SurfaceRisk SurfaceMapper::risk_from(const Fit& f) const {
  SurfaceRisk r;
  const double s = std::hypot(f.alpha, f.beta);
  r.slope_rad = std::atan(s);
  r.d_slope = s > 0 ? PoseGradient((f.alpha * f.d_alpha + f.beta * f.d_beta) / (s * (1 + s * s)))
                    : PoseGradient::Zero();
  double sum_sq = 0;
  PoseGradient d_sum_sq = PoseGradient::Zero();
  size_t highest = 0, lowest = 0;
  std::vector<double> residuals(offsets_.size());
  std::vector<PoseGradient> d_residuals(offsets_.size());
  for (size_t k = 0; k < offsets_.size(); ++k) {
    const double u = offsets_[k].x(), w = offsets_[k].y();
    residuals[k] = f.heights[k] - f.c - f.alpha * u - f.beta * w;
    d_residuals[k] = f.d_heights[k] - f.d_c - u * f.d_alpha - w * f.d_beta;
    sum_sq += residuals[k] * residuals[k];
    d_sum_sq += 2 * residuals[k] * d_residuals[k];
    if (residuals[k] > residuals[highest]) highest = k;
    if (residuals[k] < residuals[lowest]) lowest = k;
  }
  const double count = static_cast<double>(offsets_.size());
  r.roughness_m = std::sqrt(sum_sq / count);
  r.d_roughness = r.roughness_m > 0 ? PoseGradient(d_sum_sq / (2 * count * r.roughness_m)) : PoseGradient::Zero();
  r.step_m = residuals[highest] - residuals[lowest];
  r.d_step = d_residuals[highest] - d_residuals[lowest];
  return r;
}

}  // namespace rtgnav::terrain
