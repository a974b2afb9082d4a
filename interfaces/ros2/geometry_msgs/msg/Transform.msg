# A rigid transform: translation [m] and rotation.
Vector3 translation
Quaternion rotation
