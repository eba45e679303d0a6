// A plane wave at normal incidence on a fluid-solid interface (issue 20, case 1):
// an inviscid fluid (density rho_f, bulk modulus K) and a solid in uniaxial
// strain (the wave's: plane strain with no lateral motion), whose normal stress
// travels at the dilatational speed c_s = sqrt((lambda + 2 mu)/rho_s).  With the
// impedances Z_f = rho_f c_f and Z_s = rho_s c_s, continuity of the normal
// velocity and of the normal stress (sigma_xx = -p in the fluid) give, for the
// pressure p_i of the incident wave,
//   reflected pressure   p_r = R p_i,          R = (Z_s - Z_f)/(Z_s + Z_f),
//   transmitted stress   sigma_xx = -T p_i,    T = 2 Z_s/(Z_s + Z_f) = 1 + R,
// (Kinsler et al., Fundamentals of Acoustics, 4th ed., sec. 6.2), and the
// solid's pressure -tr(sigma)/3 = K_s/(lambda + 2 mu) (-sigma_xx) with
// K_s/(lambda + 2 mu) = (1 + nu)/(3 (1 - nu)): at the interface the solid's
// pressure is that fraction of the fluid's, at every instant.
#pragma once
#include <cmath>

namespace unifsi::analytic {

struct PlaneWaveInterface {
    double rhoF, K;          // the fluid
    double E, nu, rhoS;      // the solid (plane strain)
    double fluidSpeed() const { return std::sqrt(K / rhoF); }
    double solidModulus() const { return E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)); }  // lambda + 2 mu
    double solidSpeed() const { return std::sqrt(solidModulus() / rhoS); }
    double fluidImpedance() const { return rhoF * fluidSpeed(); }
    double solidImpedance() const { return rhoS * solidSpeed(); }
    double reflection() const { return (solidImpedance() - fluidImpedance()) / (solidImpedance() + fluidImpedance()); }
    double transmission() const { return 2 * solidImpedance() / (solidImpedance() + fluidImpedance()); }
    double pressureJump() const { return (1 + nu) / (3 * (1 - nu)); }  // p_s / p_f at the interface
};

}  // namespace unifsi::analytic
