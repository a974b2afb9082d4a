# A span of time: seconds plus nanoseconds (nanosec < 1e9).
int32 sec
uint32 nanosec
