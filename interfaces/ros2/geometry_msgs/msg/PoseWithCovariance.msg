# A pose with the row-major 6x6 covariance of (x, y, z, rot x, rot y, rot z).
Pose pose
float64[36] covariance
