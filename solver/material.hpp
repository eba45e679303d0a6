// A Hookean (linear elastic) solid, Eq. 3 of the paper, in two dimensions.
//   plane strain: eps_zz = 0,   lambda = E nu / ((1+nu)(1-2nu))
//   plane stress: sigma_zz = 0, lambda = E nu / (1-nu^2)   (the in-plane "lambda*")
// mu = E / (2(1+nu)) in both.
#pragma once
#include "types.hpp"
#include <cmath>
#include <limits>

namespace unifsi {

enum class Plane { strain, stress };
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
    Tensor2 stress(const Tensor2& G) const {
        return mu() * (G + G.transpose()) + lambda() * G.trace() * Tensor2::Identity();
    }
    // Dilatational wave speed of the 2D medium, sqrt((2mu+lambda)/rho).
    double dilatationalSpeed() const { return std::sqrt((2.0 * mu() + lambda()) / rho); }
};

}  // namespace unifsi
