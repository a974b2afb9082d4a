// rtgnav_msgs/SplineTrajectory <-> QuinticSpline<3>: the pieces (lowest order first, six
// coefficients per piece and axis) both ways. Header-only, for components and tools that
// already use rtgnav_msgs (the planner library itself knows nothing of messages).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rtgnav_msgs/msg/spline_trajectory.hpp"
#include "rtgnav_planner/quintic_spline.hpp"

namespace rtgnav::planner {

// Appends the pieces of `trajectory` to the message, flagged by piece_is_wait.
inline void append_pieces(rtgnav_msgs::msg::SplineTrajectory& message, const QuinticSpline<3>& trajectory,
                          const std::vector<bool>& piece_is_wait) {
  for (size_t i = 0; i < trajectory.pieces(); ++i) {
    message.piece_durations_s().push_back(trajectory.durations()[i]);
    message.piece_is_wait().push_back(i < piece_is_wait.size() && piece_is_wait[i]);
    const auto& c = trajectory.coefficients(i);
    for (int k = 0; k < 6; ++k) {
      message.coefficients_x().push_back(c(k, 0));
      message.coefficients_y().push_back(c(k, 1));
      message.coefficients_yaw().push_back(c(k, 2));
    }
  }
}

// The message's trajectory; throws std::invalid_argument naming what is wrong (no pieces,
// coefficient counts, durations <= 0, non-finite coefficients).
inline QuinticSpline<3> spline_from_message(const rtgnav_msgs::msg::SplineTrajectory& message) {
  const size_t pieces = message.piece_durations_s().size();
  if (pieces == 0) throw std::invalid_argument("it has no pieces");
  for (const auto* axis : {&message.coefficients_x(), &message.coefficients_y(), &message.coefficients_yaw()}) {
    if (axis->size() != 6 * pieces) {
      throw std::invalid_argument(std::to_string(pieces) + " pieces need " + std::to_string(6 * pieces) +
                                  " coefficients per axis, got " + std::to_string(axis->size()));
    }
  }
  std::vector<QuinticSpline<3>::Coefficients> coefficients(pieces);
  for (size_t i = 0; i < pieces; ++i) {
    for (int k = 0; k < 6; ++k) {
      coefficients[i](k, 0) = message.coefficients_x()[6 * i + size_t(k)];
      coefficients[i](k, 1) = message.coefficients_y()[6 * i + size_t(k)];
      coefficients[i](k, 2) = message.coefficients_yaw()[6 * i + size_t(k)];
    }
  }
  return QuinticSpline<3>::from_pieces(message.piece_durations_s(), coefficients);
}

}  // namespace rtgnav::planner
