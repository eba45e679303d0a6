// A count of the program's heap allocations (every operator new), so that a
// run can report how many its time steps make: "no allocation inside the
// time loop" is then measured (summary.json, make bench), not assumed.
#pragma once

namespace unifsi {

long heapAllocations();

}  // namespace unifsi
