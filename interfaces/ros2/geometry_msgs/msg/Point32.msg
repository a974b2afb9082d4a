# A position with float32 coordinates [m].
float32 x
float32 y
float32 z
