# Linear [m/s^2] and angular [rad/s^2] acceleration.
Vector3 linear
Vector3 angular
