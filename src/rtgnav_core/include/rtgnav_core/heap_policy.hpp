// How a process's heap hands memory back: set once by the executables' main()s.
#pragma once

namespace rtgnav {

/// Keeps freed heap memory in the process for the next allocation of its size, instead of
/// glibc's defaults: blocks from 128 KiB up mapped and unmapped on every allocation, and
/// the heap's top trimmed back to the kernel when 128 KiB of it is free. Either way the
/// next allocation page-faults its memory in again. A scan, a map message or a plan buffer
/// every cycle then costs page faults every cycle (9 % of the composed mission's wall time
/// here). What is kept is what the process has already needed; an allocation of 32 MiB or
/// more is still mapped on its own. Returns false if glibc refused either setting.
bool keep_freed_heap_memory();

}  // namespace rtgnav
