// Implicit time schemes, written as the coefficients of a backward
// difference:  d(phi)/dt at t^{n+1} = c0 phi^{n+1} + c1 phi^n + c2 phi^{n-1}.
//   Euler implicit (first order):  c = (1, -1, 0) / dt
//   BDF2, three-level backward differencing (second order):  c = (3/2, -2, 1/2) / dt
// A second derivative is the first derivative applied twice: the rate
// dphi/dt^{n+1} is formed with the same coefficients and differenced again.
//
// Start-up of BDF2.  The load is applied at t = 0 to a body at rest, so the
// solution has a kink there (its acceleration jumps).  A BDF2 stencil that
// reaches back across t = 0 (using the rest history phi^{-1}) makes a one-time
// O(dt) error that never decays: the scheme would be first order.  So the
// first step (`start`) uses a one-step method -- Euler for a first
// derivative, and for a second derivative the trapezoidal rate
// V^1 = 2 (D^1 - D^0)/dt - V^0 with a^1 = (V^1 - V^0)/dt -- and BDF2 takes
// over from the second step, whose stencil lies on the smooth branch t >= 0.
#pragma once
#include <string>
#include <vector>

namespace unifsi {

enum class Scheme { euler, bdf2 };
const char* schemeName(Scheme s);

struct TimeScheme {
    Scheme scheme;
    double dt;
    bool start = false;  // the first step (see above)
    bool bdf2() const { return scheme == Scheme::bdf2 && !start; }
    double c0() const { return bdf2() ? 1.5 / dt : 1.0 / dt; }
    double c1() const { return bdf2() ? -2.0 / dt : -1.0 / dt; }
    double c2() const { return bdf2() ? 0.5 / dt : 0.0; }
};

// The last two time levels of a field (cell values).
template <class T>
struct History {
    std::vector<T> old, oldOld;  // phi^n, phi^{n-1}
    void push(const std::vector<T>& current) { oldOld = old; old = current; }
    // c1 phi^n + c2 phi^{n-1}: the explicit part of d(phi)/dt
    T explicitPart(const TimeScheme& s, int i) const { return s.c1() * old[i] + s.c2() * oldOld[i]; }
};

// For the second derivative of D with its rate V = dD/dt:
//   V^{n+1} = rateCoeff D^{n+1} + rateExplicit,   a^{n+1} = accelCoeff V^{n+1} + accelExplicit
struct SecondDerivative {
    double rateCoeff, accelCoeff;
    template <class T>
    static T rateExplicit(const TimeScheme& s, const History<T>& D, const History<T>& V, int i) {
        bool trapezoidal = s.start && s.scheme == Scheme::bdf2;
        return trapezoidal ? T(-2.0 / s.dt * D.old[i] - V.old[i]) : D.explicitPart(s, i);
    }
    template <class T>
    static T accelExplicit(const TimeScheme& s, const History<T>& V, int i) { return V.explicitPart(s, i); }
    static SecondDerivative of(const TimeScheme& s) {
        bool trapezoidal = s.start && s.scheme == Scheme::bdf2;
        return {trapezoidal ? 2.0 / s.dt : s.c0(), s.c0()};
    }
};

}  // namespace unifsi
