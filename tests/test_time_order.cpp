// Order of accuracy in time of the displacement formulation: Euler implicit
// is first order, BDF2 second order.
//
// A manufactured space-time solution D = D_s(x) (1 - cos(w t)), at rest at
// t = 0 and zero on the (fixed) boundary, driven by the body force
//   f = rho D_s w^2 cos(w t) - div(sigma(D_s)) (1 - cos(w t)).
// A step load would excite every mode of the mesh, and those with w dt > 1
// stay outside the asymptotic range; the smooth forcing keeps the response
// in the resolved modes.  On a fixed mesh, the tip value at t = T under dt,
// dt/2, dt/4 gives the observed order
//   p = log2(|D(dt) - D(dt/2)| / |D(dt/2) - D(dt/4)|),
// with the outer loops converged tightly so that the splitting error does
// not pollute it.
#include "formulations/displacement_solver.hpp"
#include "manufactured.hpp"
#include "catch.hpp"
#include <cmath>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

namespace {
const double w = 2.0;
constexpr double pi = M_PI;

double valueAt(Scheme scheme, double dt, double T) {
    Elasticity mat{1.0, 0.3, 1.0, Plane::strain};
    auto Ds = [](const Vec2& x) { return Vec2(std::sin(pi * x.x()) * std::sin(pi * x.y()), 0.5 * std::sin(pi * x.x()) * std::sin(2 * pi * x.y())); };
    // div(sigma(D_s)) for D_s = (sin(pi x) sin(pi y), 0.5 sin(pi x) sin(2 pi y))
    auto divSigma = [mat](const Vec2& x) {
        double mu = mat.mu(), lambda = mat.lambda(), a = pi * x.x(), b = pi * x.y();
        double uxx = -pi * pi * std::sin(a) * std::sin(b), uyy = uxx, uxy = pi * pi * std::cos(a) * std::cos(b);
        double vxx = -0.5 * pi * pi * std::sin(a) * std::sin(2 * b), vyy = -2.0 * pi * pi * std::sin(a) * std::sin(2 * b);
        double vxy = pi * pi * std::cos(a) * std::cos(2 * b);
        return Vec2((2 * mu + lambda) * uxx + mu * uyy + (lambda + mu) * vxy,
                    mu * vxx + (2 * mu + lambda) * vyy + (lambda + mu) * uxy);
    };
    Mesh mesh = rectangleMesh(0, 0, 1, 1, 8, 8, 1.0);
    DisplacementBCs bcs;
    for (auto& bc : bcs) bc = fixedBC([](const Vec2&) { return Vec2(0, 0); });
    SolverControls c;
    c.tolerance = 1e-12;
    c.maxOuter = 1000;
    auto f = [=](const Vec2& x, double t) {
        return Vec2(mat.rho * Ds(x) * w * w * std::cos(w * t) - divSigma(x) * (1 - std::cos(w * t)));
    };
    DisplacementSolver s(mesh, mat, std::move(bcs), TimeScheme{scheme, dt}, c, atCellCentres(mesh, f));
    long n = std::lround(T / dt);
    for (long i = 0; i < n; ++i) REQUIRE(s.advance().converged);
    Vec2 p(0.3, 0.4);
    return s.displacementAt(mesh.findCell(p), p).x();
}

double observedTimeOrder(Scheme scheme, double dt, double T) {
    double a = valueAt(scheme, dt, T), b = valueAt(scheme, dt / 2, T), c = valueAt(scheme, dt / 4, T);
    INFO("values " << a << " " << b << " " << c);
    return observedOrder(std::abs(a - b), std::abs(b - c));
}
}  // namespace

TEST_CASE("Euler implicit is first order in time", "[time][order]") {
    double p = observedTimeOrder(Scheme::euler, 0.0025, 1.0);
    INFO("observed order " << p);
    CHECK(p > 0.9);
    CHECK(p < 1.1);
}

TEST_CASE("BDF2 is second order in time", "[time][order]") {
    double p = observedTimeOrder(Scheme::bdf2, 0.0025, 1.0);
    INFO("observed order " << p);
    CHECK(p > 1.9);
    CHECK(p < 2.1);
}
