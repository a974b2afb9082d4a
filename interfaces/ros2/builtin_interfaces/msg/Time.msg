# A point in time: seconds and nanoseconds since the epoch of the clock it came from.
int32 sec
uint32 nanosec
