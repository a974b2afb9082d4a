#include "rtgnav_planner/trajectory_evaluation.hpp"

#include <cmath>
#include <iomanip>
#include <limits>

namespace rtgnav::planner {

TrajectoryEvaluation evaluate_trajectory(const QuinticSpline<3>& trajectory, const terrain::SurfaceMapper& terrain,
                                         const power::PowerConfig& power, double rate_hz, double start_time_s) {
  TrajectoryEvaluation result;
  const double duration = trajectory.duration();
  const size_t count = size_t(std::ceil(duration * rate_hz)) + 1;
  std::vector<power::TrajectorySample> model_samples;
  model_samples.reserve(count);
  result.samples.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const double t = std::min(duration, double(i) / rate_hz);
    const Eigen::Vector3d p = trajectory.position(t), v = trajectory.velocity(t), a = trajectory.acceleration(t);
    const terrain::SurfacePose pose = terrain.pose(p.x(), p.y(), p.z());
    power::TrajectorySample sample;
    sample.time_s = start_time_s + t;
    sample.state.xdot_m_s = v.x();
    sample.state.ydot_m_s = v.y();
    sample.state.xddot_m_s2 = a.x();
    sample.state.yddot_m_s2 = a.y();
    sample.state.psi_rad = p.z();
    sample.state.omega_rad_s = v.z();
    sample.state.omegadot_rad_s2 = a.z();
    sample.state.phi_rad = pose.pitch_rad;
    sample.state.xi_rad = pose.attitude_rad;
    sample.panel_normal = pose.normal;
    const power::MotionPower terms = power::motion_power(power.rover, sample.state, power.options);
    result.samples.push_back({sample.time_s, p.x(), p.y(), p.z(), terms.body_speed_m_s,
                              terms.body_acceleration_m_s2, v.z(), a.z(),
                              pose.pitch_rad, pose.attitude_rad, terms.linear.value_w, terms.rotational.value_w,
                              terms.resistance.value_w, terms.consumed.value_w});
    sample.consumed_w = terms.consumed.value_w;  // evaluated once: the profile takes it
    model_samples.push_back(sample);
    if (t >= duration) break;
  }
  result.profile = power::evaluate_power_profile(model_samples, power.rover, power.sources, power.battery, power.options);
  return result;
}

void write_csv(std::ostream& out, const std::vector<DenseSample>& samples) {
  out << "t,x,y,psi,v_B,a_B,omega,omegadot,phi,xi,P_lin,P_rot,P_res,P_cons\n" << std::setprecision(10);
  for (const DenseSample& s : samples) {
    out << s.t_s << ',' << s.x_m << ',' << s.y_m << ',' << s.psi_rad << ',' << s.v_body_m_s << ',' << s.a_body_m_s2
        << ',' << s.omega_rad_s << ',' << s.omegadot_rad_s2 << ',' << s.phi_rad << ',' << s.xi_rad << ',' << s.p_lin_w
        << ',' << s.p_rot_w << ',' << s.p_res_w << ',' << s.p_cons_w << '\n';
  }
}

double power_limited_speed(const power::RoverParameters& rover, double phi_rad, double limit_w,
                           const power::MotionPowerOptions& options) {
  // Steady driving along the slope at body speed v_B: P_cons(v_B) rises with v_B on the
  // flat and uphill (and downhill once resistance beats gravity): the largest v_B within
  // the limit is found by bisection on [0, v_max] against the power model itself.
  auto consumed = [&](double v_body) {
    power::MotionState state;
    state.xdot_m_s = v_body * std::cos(phi_rad);
    state.phi_rad = phi_rad;
    return power::motion_power(rover, state, options).consumed.value_w;
  };
  if (consumed(0.0) > limit_w) return 0.0;
  if (consumed(rover.limits.v_max_m_s) <= limit_w) return rover.limits.v_max_m_s;
  double low = 0.0, high = rover.limits.v_max_m_s;
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (low + high);
    (consumed(middle) <= limit_w ? low : high) = middle;
  }
  return low;
}

double power_limited_minimum_time(const std::vector<Eigen::Vector2d>& path, const terrain::SurfaceMapper& terrain,
                                  const power::PowerConfig& power, double step_m) {
  const double limit = power.cap_w();
  double total_s = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d segment = path[i] - path[i - 1];
    const double length = segment.norm();
    if (length == 0) continue;
    const double heading = std::atan2(segment.y(), segment.x());
    const int steps = std::max(1, int(std::ceil(length / step_m)));
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d p = path[i - 1] + segment * ((k + 0.5) / steps);
      const double phi = terrain.pose(p.x(), p.y(), heading).pitch_rad;
      const double v_body = power_limited_speed(power.rover, phi, limit, power.options);
      if (v_body <= 0) return std::numeric_limits<double>::infinity();  // the cap does not even cover standing still
      total_s += (length / steps) / (v_body * std::cos(phi));  // ds is projected: v_P = v_B cos(phi)
    }
  }
  return total_s;
}

}  // namespace rtgnav::planner
