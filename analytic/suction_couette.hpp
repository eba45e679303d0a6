// Couette flow with uniform suction (issue 20, the convective term): a viscous
// fluid between two porous walls, y = 0 at rest and y = h moving in its own
// plane with U0, a uniform cross-flow V through both (in at the bottom, out at
// the top).  Continuity gives v = V everywhere, the y momentum a uniform
// pressure, and the x momentum the balance of convection and diffusion
//   rho V u' = eta u'',   u(0) = 0, u(h) = U0:
//   u(y) = U0 (exp(V y / nu) - 1) / (exp(V h / nu) - 1),  nu = eta / rho.
// With Re = V h / nu large it is the asymptotic suction profile of the moving
// wall (Schlichting & Gersten, Boundary-Layer Theory, "asymptotic suction
// profile"), whose displacement thickness is nu / V; with Re -> 0 the linear
// Couette profile.  A steady exact solution of the Navier-Stokes equations
// with U.grad(U) != 0: without the convective term the computed profile is
// the linear one.
#pragma once
#include <cmath>

namespace unifsi::analytic {

struct SuctionCouette {
    double U0, V, nu, h;  // wall speed, suction velocity [m/s], kinematic viscosity [m^2/s], gap [m]

    double reynolds() const { return V * h / nu; }
    double velocity(double y) const { return U0 * std::expm1(V * y / nu) / std::expm1(reynolds()); }
    // The displacement thickness of the moving wall's layer, int_0^h u/U0 dy
    // = nu/V - h/(exp(Re) - 1): nu/V for a thin layer.
    double displacementThickness() const { return nu / V - h / std::expm1(reynolds()); }
};

}  // namespace unifsi::analytic
