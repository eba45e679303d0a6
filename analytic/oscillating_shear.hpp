// Oscillating shear through a viscous fluid layer into an elastic layer (issue 20,
// case 3; the parallel-plate benchmark of Eulerian FSI codes, Sugiyama et al.,
// J. Comput. Phys. 230, 2011): an elastic layer 0 < y < Hs bonded to a fixed wall
// at y = 0, a Newtonian fluid layer Hs < y < Hs + Hf above it, and a wall at the
// top moving in its own plane with the velocity V sin(omega t).  All motion is
// along x and depends on y and t alone; the time-periodic state is
// u(y, t) = Im(U(y) e^{i omega t}) with the complex amplitude U of
//   solid:  -omega^2 rho_s D = mu_s D'',  U = i omega D:  U'' = -k^2 U, k = omega sqrt(rho_s/mu_s),
//           U = A sin(k y)                                      (U(0) = 0),
//   fluid:  i omega rho_f U = eta U'',  U'' = q^2 U, q = (1 + i)/delta, delta = sqrt(2 eta/(rho_f omega)),
//           U = B cosh(q (y - Hs)) + C sinh(q (y - Hs)),
// and at the interface one velocity, B = A sin(k Hs), and one shear stress,
// mu_s D' = eta U':  mu_s k A cos(k Hs)/(i omega) = eta q C; at the top U = V.
#pragma once
#include <complex>

namespace unifsi::analytic {

struct OscillatingShear {
    double rhoF, eta, Hf;   // the fluid layer
    double rhoS, muS, Hs;   // the elastic layer
    double V, omega;        // the top wall's velocity amplitude [m/s] and angular frequency [rad/s]

    using C = std::complex<double>;
    // The complex velocity amplitude U(y), 0 <= y <= Hs + Hf.
    C amplitude(double y) const;
    // u(y, t) = Im(U(y) e^{i omega t}): the top wall moves with V sin(omega t).
    double velocity(double y, double t) const { return std::imag(amplitude(y) * std::exp(C(0, omega * t))); }
    // The shear stress tau_xy(y, t) (continuous through the interface).
    double shearStress(double y, double t) const;
    double penetrationDepth() const;  // the fluid's delta = sqrt(2 eta/(rho_f omega))
};

}  // namespace unifsi::analytic
