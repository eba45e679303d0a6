// A Hookean (linear elastic) solid, Eq. 3 of the paper, in two dimensions.
//   plane strain: eps_zz = 0,   lambda = E nu / ((1+nu)(1-2nu))
//   plane stress: sigma_zz = 0, lambda = E nu / (1-nu^2)   (the in-plane "lambda*")
// mu = E / (2(1+nu)) in both.
#pragma once
#include "core/types.hpp"
#include <cmath>
#include <limits>

namespace unifsi {

enum class Plane { strain, stress };

// A stress of Hooke's form in the plane, sigma = mu (G + G^T) + lambda tr(G) I,
// G = grad(D).  The displacement formulation uses the material's lambda; the
// velocity-pressure formulation its deviatoric part, lambda = -a (see
// Elasticity::devTraceCoefficient).
struct Hooke {
    double mu, lambda;
    Tensor2 stress(const Tensor2& G) const {
        return mu * (G + G.transpose()) + lambda * G.trace() * Tensor2::Identity();
    }
    // Axisymmetric, with the hoop strain h = D_r/r: the in-plane stress (h in
    // the trace) and the hoop stress sigma_theta.
    Tensor2 stress(const Tensor2& G, double hoop) const { return stress(G) + lambda * hoop * Tensor2::Identity(); }
    double hoopStress(const Tensor2& G, double hoop) const { return 2.0 * mu * hoop + lambda * (G.trace() + hoop); }
    // The part of div(sigma) taken implicitly per component: (2mu + lambda) laplacian(D)
    double implicitStiffness() const { return 2.0 * mu + lambda; }
};
inline const char* planeName(Plane p) { return p == Plane::strain ? "strain" : "stress"; }

struct Elasticity {
    double E, nu, rho;
    Plane plane;

    double mu() const { return E / (2.0 * (1.0 + nu)); }
    double lambda() const {
        if (plane == Plane::stress) return E * nu / (1.0 - nu * nu);
        if (nu >= 0.5) return std::numeric_limits<double>::infinity();
        return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    }
    // Eq. 5 with grad(D)(i,j) = dD_i/dx_j:  sigma = mu (G + G^T) + lambda tr(G) I
    Tensor2 stress(const Tensor2& G) const { return hooke().stress(G); }
    Hooke hooke() const { return {mu(), lambda()}; }

    // The velocity-pressure split sigma = dev(sigma) - p I (Eq. 11), with p the
    // 3D hydrostatic pressure -tr(sigma)/3 in both planes, and in-plane
    //   dev(sigma) = mu (G + G^T) - a tr(G) I,   p = -K tr(G):
    // plane strain (eps_zz = 0): a = 2mu/3 and K = lambda + 2mu/3, the bulk
    //   modulus: dev(sigma) = 2 mu dev(eps), the -(2/3)mu of Eq. 12;
    // plane stress (sigma_zz = 0): eps_zz = -nu/(1-nu) tr(G), so the 3D trace
    //   is tr3 = (1-2nu)/(1-nu) tr(G), so a = (2mu/3)(1-2nu)/(1-nu) and
    //   K = E / (3(1-nu)) (the bulk modulus times tr3/tr(G)).
    // In both, K - a = lambda (in-plane), so dev(sigma) - pI is Hooke's law.
    double devTraceCoefficient() const {
        return plane == Plane::strain ? 2.0 * mu() / 3.0 : 2.0 * mu() / 3.0 * (1 - 2 * nu) / (1 - nu);
    }
    double pressureModulus() const {  // K of p = -K tr(G); infinite for nu = 0.5 in plane strain
        if (plane == Plane::stress) return E / (3.0 * (1.0 - nu));
        if (nu >= 0.5) return std::numeric_limits<double>::infinity();
        return E / (3.0 * (1.0 - 2.0 * nu));
    }
    double compressibility() const { return 1.0 / pressureModulus(); }  // psi / rho0 = 1/K (0 if incompressible)
    Hooke deviatoric() const { return {mu(), -devTraceCoefficient()}; }

    // The out-of-plane stress Hooke's law gives with the in-plane stress s:
    // plane strain (eps_zz = 0) sigma_zz = nu (sxx + syy); plane stress 0.
    // (A run's sigma_zz from its pressure, -3p - tr(s), is fields.hpp's
    // outOfPlaneStress: the same for the displacement formulation, whose p is
    // derived with this one.)
    double outOfPlaneStress(const Tensor2& s) const { return plane == Plane::strain ? nu * s.trace() : 0.0; }

    // Dilatational wave speed of the 2D medium, sqrt((2mu+lambda)/rho).
    double dilatationalSpeed() const { return std::sqrt((2.0 * mu() + lambda()) / rho); }
};

}  // namespace unifsi
