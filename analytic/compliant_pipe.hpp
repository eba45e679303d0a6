// Pressure waves in a liquid-filled elastic pipe (issue 21): water hammer.
// A liquid (rho_f, K_f) in a pipe of inner radius a = D/2 and wall thickness
// e (outer radius b = a + e), Young's modulus E and Poisson's ratio nu, free
// outside.  In a wave much longer than the pipe's radius the wall answers
// quasi-statically, and the cross-section A = pi a^2 grows with the pressure
// by (1/A) dA/dp = 2 u(a)/(a p), u(a) the inner face's radial displacement
// under p; the liquid's 1D mass and momentum balances then give
//   1/c^2 = rho_f (1/K_f + (1/A) dA/dp).
// u(a) from Lame's thick tube (analytic/lame.hpp) depends on how the wall is
// held along the axis:
//   sigma_z = 0 (free to shorten):  (1/A) dA/dp = (2/E) [(b^2 + a^2)/(b^2 - a^2) + nu],
//   eps_z = 0 (anchored):           (1/A) dA/dp = (2(1+nu)/E) [(1 - 2nu) a^2 + b^2]/(b^2 - a^2),
//   sigma_z = p a^2/(b^2 - a^2) (closed ends: the wall carries the thrust
//   of the end caps, free to stretch):
//                                   (1/A) dA/dp = (2/E) [(b^2 + (1 - nu) a^2)/(b^2 - a^2) + nu]
// (hoop strain at a, (sigma_t - nu (sigma_r + sigma_z))/E with Lame's sigma_r,
// sigma_t, which no axial stress changes).
// For a thin wall all are D/(E e) times Korteweg's Poisson factor psi:
// psi = 1 (free), 1 - nu^2 (anchored), 1 - nu/2 (closed ends), and
//   c = sqrt((K_f/rho_f) / (1 + psi K_f D/(E e)))        (Korteweg 1878),
// the thin-wall limit of the thick forms (their ratio to it -> 1 as e/D -> 0).
// A wave front of speed c carries the liquid's velocity step dv with the
// pressure step dp = rho_f c dv (Joukowsky 1898), and stretches a thin wall
// by the hoop strain dp D/(2 E e) (sigma_theta = dp a/e, free axially).
// With nu = 0 the wall's axial stress does not move its radius: the forms of
// both restraints coincide (psi = 1).  Where it holds: wavelengths long
// against a (the liquid's radial inertia disperses shorter ones), wall inertia
// small (rho_s a^2 omega^2 / E << 1); with nu > 0 the wall's own axial wave
// (at sqrt(E/rho_s)) couples to the liquid's through the Poisson effect, and
// the speed lies between the restraints' (Skalak 1956; Tijsseling 1996).
#pragma once
#include <cmath>

namespace unifsi::analytic {

enum class AxialRestraint { free, anchored, closedEnds };

struct CompliantPipe {
    double rhoF, Kf;  // the liquid
    double a, e;      // inner radius D/2 and wall thickness [m]
    double E, nu;     // the wall
    AxialRestraint restraint = AxialRestraint::free;

    double D() const { return 2 * a; }
    double b() const { return a + e; }
    double rigidSpeed() const { return std::sqrt(Kf / rhoF); }
    double psi() const {
        return restraint == AxialRestraint::free ? 1.0 : restraint == AxialRestraint::anchored ? 1.0 - nu * nu : 1.0 - nu / 2;
    }
    // Korteweg's thin-wall speed
    double kortewegSpeed() const { return rigidSpeed() / std::sqrt(1.0 + psi() * Kf * D() / (E * e)); }
    // (1/A) dA/dp of the thick wall [1/Pa]
    double distensibility() const {
        const double a2 = a * a, b2 = b() * b();
        if (restraint == AxialRestraint::free) return 2.0 / E * ((b2 + a2) / (b2 - a2) + nu);
        if (restraint == AxialRestraint::closedEnds) return 2.0 / E * ((b2 + (1 - nu) * a2) / (b2 - a2) + nu);
        return 2.0 * (1 + nu) / E * ((1 - 2 * nu) * a2 + b2) / (b2 - a2);
    }
    double thickSpeed() const { return 1.0 / std::sqrt(rhoF * (1.0 / Kf + distensibility())); }
    // Joukowsky's pressure step for a velocity step dv at speed c
    double joukowsky(double c, double dv) const { return rhoF * c * dv; }
    // The thin wall's hoop strain under dp
    double thinHoopStrain(double dp) const { return dp * D() / (2 * E * e); }
    // The thick wall's hoop strain u/r at radius r in [a, b] under dp (sigma_z = 0: Lame's plane stress)
    double hoopStrain(double dp, double r) const {
        const double A = dp * a * a / (b() * b() - a * a), B = A * b() * b();
        return ((A + B / (r * r)) - nu * (A - B / (r * r))) / E;
    }
    // The wall's modulus for a given slowing c_rigid / c of the thin formula
    static double modulusFor(double Kf, double a, double e, double psi, double slowing) {
        return psi * Kf * 2 * a / (e * (slowing * slowing - 1.0));
    }
};

}  // namespace unifsi::analytic
