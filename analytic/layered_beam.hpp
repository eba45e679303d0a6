// A beam of layers through its height (a composite, transformed-section beam):
// the section's stiffnesses from the layers, the end deflection of a cantilever
// under an end shear and its first frequency.
//
//   neutral axis  y0 = sum E_i A_i y_i / sum E_i A_i
//   EI            = sum E_i (h_i^3/12 + h_i (y_i - y0)^2)         (per unit depth)
//   shear         tau(y) = F Q(y) / EI,  Q(y) = int_y^top E (y' - y0) dy'
//   shear stiffness, energy-consistent: 1/(kappa G A) = int Q(y)^2 / (EI^2 G(y)) dy
//                 (5/6 G h for one layer: the usual shear coefficient)
//   deflection    delta = F L^3 / (3 EI) + F L / (kappa G A)
// with E the plane's modulus (plane strain: E/(1 - nu^2) per layer) and F the
// end force per unit depth.  The clamp of 2D elasticity is stiffer than the
// beam's (it also holds the section's warping): the difference falls as (h/L)^2.
#pragma once
#include "beam.hpp"
#include <vector>

namespace unifsi::analytic {

struct Layer {
    double E, nu, rho, thickness;  // E and nu as the plane sees them (planeStrainEquivalent in plane strain)
};

// Layers listed from the bottom (y = 0) up.
BeamSection layeredSection(const std::vector<Layer>& layers);
double neutralAxis(const std::vector<Layer>& layers);  // y0 above the bottom
double layeredCantileverDeflection(double F, double L, const std::vector<Layer>& layers);

}  // namespace unifsi::analytic
