// Implicit time schemes, written as the coefficients of a backward
// difference:  d(phi)/dt at t^{n+1} = c0 phi^{n+1} + c1 phi^n + c2 phi^{n-1}.
//   Euler implicit (first order):  c = (1, -1, 0) / dt
//   BDF2, three-level backward differencing (second order):  c = (3/2, -2, 1/2) / dt
// A second derivative is the first derivative applied twice: the rate
// dphi/dt^{n+1} is formed with the same coefficients and differenced again.
// Starting from rest, the history phi^{-1} = phi^0 is exact, so BDF2 needs no
// Euler start-up step.
#pragma once
#include <string>
#include <vector>

namespace unifsi {

enum class Scheme { euler, bdf2 };
const char* schemeName(Scheme s);

struct TimeScheme {
    Scheme scheme;
    double dt;
    double c0() const { return scheme == Scheme::euler ? 1.0 / dt : 1.5 / dt; }
    double c1() const { return scheme == Scheme::euler ? -1.0 / dt : -2.0 / dt; }
    double c2() const { return scheme == Scheme::euler ? 0.0 : 0.5 / dt; }
};

// The last two time levels of a field (cell values).
template <class T>
struct History {
    std::vector<T> old, oldOld;  // phi^n, phi^{n-1}
    void push(const std::vector<T>& current) { oldOld = old; old = current; }
    // c1 phi^n + c2 phi^{n-1}: the explicit part of d(phi)/dt
    T explicitPart(const TimeScheme& s, int i) const { return s.c1() * old[i] + s.c2() * oldOld[i]; }
};

}  // namespace unifsi
