// What `make study-stability` measured (reports/stability/README.md), as
// warnings for the settings inside a region it found growing: a run there is
// not refused (a study may want exactly that), but it is told.
#pragma once
#include <string>
#include <vector>

namespace unifsi {

struct Scene;

// The Courant number c dt / (smallest cell size), c the dilatational wave
// speed of the plane (0 for a static run, infinite for an incompressible solid).
double courantNumber(const Scene& s);
// One sentence per measured finding that applies to the scene (none: empty).
std::vector<std::string> knownGrowth(const Scene& s);

}  // namespace unifsi
