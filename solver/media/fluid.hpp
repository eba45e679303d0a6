// A Newtonian fluid (the paper's Eq. 6), barotropic with the linearised Eq. 14:
//   sigma = 2 eta dev(eps_dot) - p I,   psi dp/dt + div(U) = 0,  psi = 1/K (per unit rho0).
// On the velocity-pressure unknowns it is the solid of Eqs. 12-14 with no shear
// modulus: integrated in time, Eq. 14 is p = -K div(D), the solid's relation.
//
// A shear modulus of exactly zero leaves a fluid's displacement free where no
// inertia holds it (the static solve: a fluid at rest carries only its pressure,
// so its rotational displacement is arbitrary) and makes a pressure face's
// traction condition singular.  A fluid is therefore given the shear modulus
// kShearRegulariser = 1e-8 times the smallest of its bulk modulus and the shear
// moduli of the solids on the grid (Materials): small against every stress the
// scene's physics carries -- the fluid's pressure, and the shear stresses of
// the solids and so of a viscous layer driving them -- so that pressures,
// stresses and wave speeds move by about 1e-8 relative (solver/README.md,
// "Fluid regions").
#pragma once
#include "media/material.hpp"
#include <cmath>
#include <limits>

namespace unifsi {

struct Fluid {
    double rho = 0;          // density [kg/m^3]
    double bulkModulus = 0;  // K [Pa] of the barotropic law (Eq. 14); infinite: incompressible
    double viscosity = 0;    // dynamic viscosity eta [Pa s]
    Convection convection = Convection::none;  // rho U.grad(U) in the momentum equation (Eq. 2)
    static constexpr double kShearRegulariser = 1e-8;

    double soundSpeed() const { return std::sqrt(bulkModulus / rho); }
    // The solid of the velocity-pressure formulation with this fluid's bulk
    // modulus and the shear modulus mu (plane strain).
    Elasticity elastic(double mu) const {
        const double K = bulkModulus;
        Elasticity e;
        const bool incompressible = std::isinf(K);  // nu = 0.5: psi = 0 (Elasticity::compressibility)
        e.E = incompressible ? 3 * mu : 9 * K * mu / (3 * K + mu);
        e.nu = incompressible ? 0.5 : (3 * K - 2 * mu) / (2 * (3 * K + mu));
        e.rho = rho;
        e.plane = Plane::strain;
        return e;
    }
};

}  // namespace unifsi
