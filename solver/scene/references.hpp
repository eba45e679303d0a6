// The closed-form answers a scene is a case of (analytic/): the cantilever's
// end deflection (Eq. 19), Lame's cylinder (Eq. 17), a plane pulse at normal
// incidence on a fluid-solid interface.  Read by `unifsi run`'s result block
// and by the probe plots.
#pragma once
#include "scene/scene.hpp"
#include <string>
#include <vector>

namespace unifsi {

struct Reference {
    double value;
    std::string label;
    // What of the recorded series it is the answer for: its final value (a
    // static run), its extreme of the reference's sign over time (a peak), or
    // nothing (a line drawn for orientation, e.g. the static deflection about
    // which a beam swings).
    enum class Of { final, peak, none } of;
};

// The references of probe p's column c ("x", "y", "Dr", "sxx", "p", ...).
std::vector<Reference> references(const Scene& s, const ProbeSpec& p, const std::string& c);

// The value of a recorded series a reference is compared with (NaN for Of::none).
double comparedValue(const Reference& r, const std::vector<double>& series);

}  // namespace unifsi
