// The velocity-pressure formulation on static problems with exact answers,
// against the displacement formulation, and incompressible without locking.
#include "formulations/displacement_solver.hpp"
#include "scene/scene.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include "catch.hpp"
#include <cmath>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

namespace {
// The static velocity-pressure solve's controls: its pressure condition, tolerance and loops.
SolverControls staticControls(PressureBC pbc, double tolerance, int maxOuter) {
    SolverControls c;
    c.pressureBC = pbc;
    c.tolerance = tolerance;
    c.maxOuter = maxOuter;
    return c;
}
// A bar [0,2] x [0,0.5] pulled by a uniform normal traction s0 on the right,
// symmetry on the left and bottom, free top: sigma_xx = s0 everywhere, so
// p = -(1+nu) s0/3 in plane strain (sigma_zz = nu s0), -s0/3 in plane stress.
struct BarResult { double maxDispError, maxPressureError; };
BarResult bar(Plane plane, double nu, PressureBC pbc) {
    Elasticity mat{2e11, nu, 7800, plane};
    const double s0 = 1e8;
    Mesh mesh = rectangleMesh(0, 0, 2, 0.5, 10, 4, 1.0);
    DisplacementBCs bcs;
    bcs[0] = symmetryBC();
    bcs[1] = tractionBC([s0](const Vec2&, const Vec2&) { return Vec2(s0, 0); });
    bcs[2] = symmetryBC();
    bcs[3] = tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 0); });
    VelocityPressureSolver s(mesh, mat, std::move(bcs), TimeScheme{Scheme::euler, 1}, staticControls(pbc, 1e-13, 2000));
    REQUIRE(s.solveSteady().converged);
    double Ep = plane == Plane::stress ? mat.E : mat.E / (1 - nu * nu);
    double nup = plane == Plane::stress ? nu : nu / (1 - nu);
    double pExact = plane == Plane::strain ? -(1 + nu) * s0 / 3 : -s0 / 3;
    BarResult r{0, 0};
    for (int i = 0; i < mesh.nCells(); ++i) {
        Vec2 x = mesh.C[i], exact(s0 * x.x() / Ep, -nup * s0 * x.y() / Ep);
        r.maxDispError = std::max(r.maxDispError, (s.D().cells[i] - exact).norm() / (s0 * 2 / Ep));
        r.maxPressureError = std::max(r.maxPressureError, std::abs(s.p().cells[i] - pExact) / std::abs(pExact));
    }
    return r;
}
}  // namespace

TEST_CASE("bar under uniform traction: the traction-balance and cell-pressure closures are exact, incompressible too",
          "[vp][static][exact]") {
    // A uniform stress has p_b = p_P: the cell-pressure closure changes nothing in the exact answer.
    for (PressureBC pbc : {PressureBC::tractionBalance, PressureBC::cellPressure})
        for (auto [plane, nu] : {std::pair{Plane::strain, 0.3}, std::pair{Plane::strain, 0.5}, std::pair{Plane::stress, 0.3}}) {
            BarResult r = bar(plane, nu, pbc);
            INFO(pressureBCName(pbc) << ", plane " << planeName(plane) << " nu " << nu << ": D error " << r.maxDispError
                                     << ", p error " << r.maxPressureError);
            CHECK(r.maxDispError < 1e-8);
            CHECK(r.maxPressureError < 1e-8);
        }
}

TEST_CASE("bar under uniform traction: the normal-momentum pressure condition is exact when compressible",
          "[vp][static][exact]") {
    for (auto [plane, nu] : {std::pair{Plane::strain, 0.3}, std::pair{Plane::stress, 0.3}, std::pair{Plane::strain, 0.49}}) {
        BarResult r = bar(plane, nu, PressureBC::normalMomentum);
        INFO("plane " << planeName(plane) << " nu " << nu << ": D error " << r.maxDispError << ", p error " << r.maxPressureError);
        CHECK(r.maxDispError < 1e-8);
        CHECK(r.maxPressureError < 1e-8);
    }
}

TEST_CASE("bar, nu = 0.5: the normal-momentum condition leaves the pressure level undetermined (documented failure)",
          "[vp][static][limits]") {
    // Every pressure condition is then of Neumann type and psi = 0: the level
    // is pinned in one cell, and the traction no longer fixes it.
    BarResult r = bar(Plane::strain, 0.5, PressureBC::normalMomentum);
    INFO("p error " << r.maxPressureError);
    CHECK(r.maxPressureError > 0.1);
}

namespace {
double staticTip(FormulationKind kind, PressureBC pbc, int nx, int ny) {
    Elasticity mat{4e9, 0.3, 1450, Plane::strain};
    Mesh mesh = rectangleMesh(0, -2.5, 20, 5, nx, ny, 1.0);
    DisplacementBCs bcs;
    bcs[0] = fixedBC([](const Vec2&) { return Vec2(0, 0); });
    bcs[1] = tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 1e6); });
    bcs[2] = tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 0); });
    bcs[3] = tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 0); });
    const Vec2 tip(20, 0);
    const int cell = mesh.findCell(tip);
    if (kind == FormulationKind::displacement) {
        SolverControls c;
        c.tolerance = 1e-10;
        c.maxOuter = 50000;
        DisplacementSolver s(mesh, mat, std::move(bcs), TimeScheme{Scheme::euler, 1}, c);
        REQUIRE(s.solveSteady().converged);
        return s.displacementAt(cell, tip).y();
    }
    VelocityPressureSolver s(mesh, mat, std::move(bcs), TimeScheme{Scheme::euler, 1}, staticControls(pbc, 1e-11, 2000));
    REQUIRE(s.solveSteady().converged);
    return s.displacementAt(cell, tip).y();
}
}  // namespace

TEST_CASE("steady limit: the velocity-pressure static deflection equals the displacement one within 0.5%",
          "[vp][static][beam]") {
    // The two discretisations differ by O(h^2) (measured 2.0% on 40x10, 0.6% on
    // 80x20): compared on 160x40, where the difference is 0.2%.
    double dDisp = staticTip(FormulationKind::displacement, PressureBC::tractionBalance, 160, 40);
    for (PressureBC pbc : {PressureBC::tractionBalance, PressureBC::normalMomentum, PressureBC::cellPressure}) {
        double dVP = staticTip(FormulationKind::velocityPressure, pbc, 160, 40);
        INFO(pressureBCName(pbc) << ": velocity-pressure " << dVP << " m, displacement " << dDisp << " m");
        CHECK(std::abs(dVP / dDisp - 1) < 0.005);
    }
}

namespace {
// An incompressible manufactured solution on the unit square (nu = 0.5, plane
// strain): D = curl of the stream function s sin^2(pi x) sin^2(pi y), zero on
// the boundary, p = P0 cos(pi x) cos(pi y); f = grad p - mu lap(D).
struct Errors { double D, p; };
Errors incompressibleError(int n) {
    const double pi = M_PI, s = 1e-3, P0 = 1e-2;
    Elasticity mat{3.0, 0.5, 1.0, Plane::strain};  // mu = 1
    const double mu = mat.mu();
    auto D = [=](const Vec2& x) {
        return Vec2(s * pi * std::pow(std::sin(pi * x.x()), 2) * std::sin(2 * pi * x.y()),
                    -s * pi * std::sin(2 * pi * x.x()) * std::pow(std::sin(pi * x.y()), 2));
    };
    auto p = [=](const Vec2& x) { return P0 * std::cos(pi * x.x()) * std::cos(pi * x.y()); };
    auto f = [=](const Vec2& x, double) {
        double X = x.x(), Y = x.y();
        double lapu = s * pi * (2 * pi * pi * std::cos(2 * pi * X) * std::sin(2 * pi * Y) -
                                4 * pi * pi * std::pow(std::sin(pi * X), 2) * std::sin(2 * pi * Y));
        double lapv = -s * pi * (-4 * pi * pi * std::sin(2 * pi * X) * std::pow(std::sin(pi * Y), 2) +
                                 2 * pi * pi * std::sin(2 * pi * X) * std::cos(2 * pi * Y));
        Vec2 gradp(-P0 * pi * std::sin(pi * X) * std::cos(pi * Y), -P0 * pi * std::cos(pi * X) * std::sin(pi * Y));
        return Vec2(gradp - mu * Vec2(lapu, lapv));
    };
    Mesh mesh = rectangleMesh(0, 0, 1, 1, n, n, 1.0);
    DisplacementBCs bcs;
    for (auto& bc : bcs) bc = fixedBC([](const Vec2&) { return Vec2(0, 0); });
    VelocityPressureSolver solver(mesh, mat, std::move(bcs), TimeScheme{Scheme::euler, 1},
                                  staticControls(PressureBC::tractionBalance, 1e-12, 3000), atCellCentres(mesh, f));
    REQUIRE(solver.solveSteady().converged);
    // p is determined up to a constant (all boundaries fixed): compare about the mean.
    double pMean = 0, vol = 0;
    for (int i = 0; i < mesh.nCells(); ++i) { pMean += solver.p().cells[i] * mesh.V[i]; vol += mesh.V[i]; }
    pMean /= vol;
    Errors e{0, 0};
    for (int i = 0; i < mesh.nCells(); ++i) {
        e.D += (solver.D().cells[i] - D(mesh.C[i])).squaredNorm() * mesh.V[i];
        e.p += std::pow(solver.p().cells[i] - pMean - p(mesh.C[i]), 2) * mesh.V[i];
    }
    return {std::sqrt(e.D / vol), std::sqrt(e.p / vol)};
}
}  // namespace

TEST_CASE("incompressible (nu = 0.5, plane strain): second-order convergence, no locking", "[vp][static][order]") {
    Errors a = incompressibleError(16), b = incompressibleError(32), c = incompressibleError(64);
    double pD1 = observedOrder(a.D, b.D), pD2 = observedOrder(b.D, c.D);
    double pp1 = observedOrder(a.p, b.p), pp2 = observedOrder(b.p, c.p);
    INFO("D errors " << a.D << " " << b.D << " " << c.D << " orders " << pD1 << " " << pD2);
    INFO("p errors " << a.p << " " << b.p << " " << c.p << " orders " << pp1 << " " << pp2);
    CHECK(pD1 >= 1.8);
    CHECK(pD2 >= 1.8);
    // The pressure converges more slowly (measured 1.2 then 1.4, rising): next to
    // the fixed walls its boundary value is an extrapolation, not a condition.
    CHECK(pp1 >= 1.1);
    CHECK(pp2 >= pp1);
    CHECK(a.D < 0.05 * 1e-3 * M_PI);  // no locking: 5% of the amplitude already on 16x16
}
