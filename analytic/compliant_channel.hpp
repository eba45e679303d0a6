// The long-wave speed of a liquid in a planar channel with elastic walls
// (issue 21): a liquid layer of half-width a (density rho_f, bulk modulus K_f)
// between walls of thickness e whose outer faces are held, in plane strain.
// A pressure p in a wave much longer than a and e presses each wall in
// uniaxial strain across its thickness, so the wall's inner face moves out by
// p e / M, M = lambda_s + 2 mu_s its P-wave modulus: the channel's half-area
// per unit length, A = a, grows by dA/dp = e / M.  Mass and momentum of the
// liquid averaged over the width (the 1D water-hammer equations) then give
//   1/c^2 = rho_f (1/K_f + (1/A) dA/dp) = rho_f (1/K_f + e/(a M)),
// the planar form of Korteweg's pipe formula.  It holds where the wall answers
// quasi-statically and the liquid moves along the channel only: wavelengths
// long against a and e (the liquid's transverse inertia, of relative order
// (k a)^2, slows the wave: dispersion) and wall inertia small, rho_s e^2 omega^2/M
// << 1 (a heavy or thick wall slows it too).
#pragma once
#include <cmath>

namespace unifsi::analytic {

struct CompliantChannel {
    double rhoF, Kf;  // the liquid
    double a, e;      // its half-width and the wall's thickness [m]
    double M;         // the wall's P-wave modulus lambda + 2 mu [Pa] (plane strain)

    // K_f e / (a M): the wall's compliance over the liquid's
    double compliance() const { return Kf * e / (a * M); }
    double liquidSpeed() const { return std::sqrt(Kf / rhoF); }
    double speed() const { return liquidSpeed() / std::sqrt(1.0 + compliance()); }
    // The wall's P-wave modulus for a given slowing factor c_liquid / c
    static double modulusFor(double Kf, double a, double e, double slowing) { return Kf * e / (a * (slowing * slowing - 1.0)); }
};

}  // namespace unifsi::analytic
