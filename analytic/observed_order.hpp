// The observed order of accuracy, written once for the tests, the studies and
// the exercises.  Refining by `ratio` (2: the mesh or the step halved) takes
// an error from e_coarse to e_fine: p = log(e_coarse / e_fine) / log(ratio).
// Without an exact answer, from three solutions a, b, c on successive
// refinements: observedOrder(a - b, b - c), NaN when the two differences have
// opposite signs (not yet in the asymptotic range; the caller says so).
#pragma once
#include <cmath>

namespace unifsi::analytic {

inline double observedOrder(double coarse, double fine, double ratio = 2.0) {
    return ratio == 2.0 ? std::log2(coarse / fine) : std::log(coarse / fine) / std::log(ratio);
}

}  // namespace unifsi::analytic
