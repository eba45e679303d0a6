// The memory of this process and of this machine, read from the system
// (Linux /proc, elsewhere getrusage and sysconf): what --max-memory and the
// coupled solve's fallback compare with.
#pragma once

namespace unifsi {

// This machine's physical memory, and the default limit (half of it).
double physicalMemoryBytes();
double defaultMemoryLimitBytes();
// This process's peak resident memory so far in bytes: Linux's VmHWM, which
// starts afresh at exec (getrusage's maxrss does not: it keeps the forking
// parent's image); elsewhere getrusage's.  NaN if neither is available.
double peakResidentBytes();
// The resident memory now (Linux VmRSS; elsewhere the peak).
double residentBytes();

}  // namespace unifsi
