// A manufactured displacement field for the elasticity tests:
//   u = s sin(x + 2y),  v = s cos(2x - y)
// with the body force f = -div(sigma(D)) and the exact stress, so that a
// solver's discretisation error can be measured on any grid.
#pragma once
#include "conditions/displacement_bc.hpp"
#include "media/material.hpp"
#include <cmath>

namespace unifsi::test {

struct Manufactured {
    Elasticity mat;
    double s = 1e-3;

    Vec2 D(const Vec2& p) const { return s * Vec2(std::sin(p.x() + 2 * p.y()), std::cos(2 * p.x() - p.y())); }
    Tensor2 gradD(const Vec2& p) const {
        double a = std::cos(p.x() + 2 * p.y()), b = std::sin(2 * p.x() - p.y());
        Tensor2 G;
        G << a, 2 * a, -2 * b, b;  // G(i,j) = dD_i/dx_j
        return s * G;
    }
    Tensor2 sigma(const Vec2& p) const { return mat.stress(gradD(p)); }
    // f = -div(sigma):  div(sigma)_x = (2mu+lambda) u_xx + mu u_yy + (lambda+mu) v_xy,
    //                   div(sigma)_y = mu v_xx + (2mu+lambda) v_yy + (lambda+mu) u_xy
    Vec2 bodyForce(const Vec2& p) const {
        double mu = mat.mu(), lambda = mat.lambda();
        double su = std::sin(p.x() + 2 * p.y()), cv = std::cos(2 * p.x() - p.y());
        double uxx = -su, uyy = -4 * su, uxy = -2 * su;
        double vxx = -4 * cv, vyy = -cv, vxy = 2 * cv;
        Vec2 div((2 * mu + lambda) * uxx + mu * uyy + (lambda + mu) * vxy,
                 mu * vxx + (2 * mu + lambda) * vyy + (lambda + mu) * uxy);
        return -s * div;
    }

    // The unit square's conditions for this field: left and bottom fixed to
    // it, right and top given its traction (or fixed too).
    DisplacementBCs boundaries(bool withTraction) const {
        const Manufactured m = *this;
        auto exact = [m](const Vec2& x) { return m.D(x); };
        auto traction = [m](const Vec2& x, const Vec2& nrm) { return Vec2(m.sigma(x) * nrm); };
        DisplacementBCs bcs;
        bcs[0] = fixedBC(exact);  // left
        bcs[1] = withTraction ? tractionBC(traction) : fixedBC(exact);
        bcs[2] = fixedBC(exact);
        bcs[3] = withTraction ? tractionBC(traction) : fixedBC(exact);
        return bcs;
    }
};

}  // namespace unifsi::test

namespace unifsi::test {

// A manufactured field of a body of revolution (x = r, y = z), regular on the
// axis (u_r odd in r, u_z even):
//   u_r = s r cos(r^2 + 2z),  u_z = s sin(r^2 - z),
// with its stress (the hoop strain u_r/r in the trace) and the body force
// f = -div(sigma) in cylindrical coordinates, derived with sympy:
//   div(sigma)_r = (1/r) d(r s_rr)/dr + ds_rz/dz - s_tt/r,
//   div(sigma)_z = (1/r) d(r s_rz)/dr + ds_zz/dz.
struct ManufacturedAxisymmetric {
    Elasticity mat;
    double s = 1e-3;

    Vec2 D(const Vec2& p) const {
        const double r = p.x(), z = p.y();
        return s * Vec2(r * std::cos(r * r + 2 * z), std::sin(r * r - z));
    }
    Tensor2 gradD(const Vec2& p) const {
        const double r = p.x(), z = p.y(), a = r * r + 2 * z, b = r * r - z;
        Tensor2 G;
        G << std::cos(a) - 2 * r * r * std::sin(a), -2 * r * std::sin(a), 2 * r * std::cos(b), -std::cos(b);
        return s * G;
    }
    double hoop(const Vec2& p) const { return s * std::cos(p.x() * p.x() + 2 * p.y()); }  // u_r / r
    Tensor2 sigma(const Vec2& p) const { return mat.hooke().stress(gradD(p), hoop(p)); }
    Vec2 bodyForce(const Vec2& p) const {
        const double r = p.x(), z = p.y(), mu = mat.mu(), l = mat.lambda();
        const double ca = std::cos(r * r + 2 * z), sa = std::sin(r * r + 2 * z), sb = std::sin(r * r - z),
                     cb = std::cos(r * r - z), r2 = r * r;
        const double fr = 2 * r * s *
                          (2 * l * r2 * ca - l * sb + 4 * l * sa + 4 * mu * r2 * ca - mu * sb + 8 * mu * sa + 2 * mu * ca);
        const double fz = s * (4 * l * r2 * ca + l * sb + 4 * l * sa + 4 * mu * r2 * sb + 4 * mu * r2 * ca + 2 * mu * sb +
                               4 * mu * sa - 4 * mu * cb);
        return Vec2(fr, fz);
    }
};

}  // namespace unifsi::test
