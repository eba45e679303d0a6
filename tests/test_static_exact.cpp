// The displacement solver on static problems with exact linear-elastic
// solutions: a uniaxial bar (linear displacement: exact to round-off) and
// pure bending (quadratic displacement: second order).
#include "formulations/displacement_solver.hpp"
#include "catch.hpp"
#include <cmath>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

TEST_CASE("uniaxial bar under end traction: exact to round-off, plane stress and plane strain", "[static][exact]") {
    for (Plane plane : {Plane::stress, Plane::strain}) {
        Elasticity mat{2e11, 0.3, 7800, plane};
        const double s0 = 1e8, L = 2, H = 0.5;
        // Exact: sigma_xx = s0; u = s0 x / E', v = -nu' s0 y / E' (E', nu' of the plane)
        double Ep = plane == Plane::stress ? mat.E : mat.E / (1 - mat.nu * mat.nu);
        double nup = plane == Plane::stress ? mat.nu : mat.nu / (1 - mat.nu);
        Mesh mesh = rectangleMesh(0, 0, L, H, 10, 4, 1.0);
        DisplacementBCs bcs;
        bcs[0] = symmetryBC();  // left: x = 0
        bcs[1] = tractionBC([s0](const Vec2&, const Vec2&) { return Vec2(s0, 0); });
        bcs[2] = symmetryBC();  // bottom: y = 0
        bcs[3] = tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 0); });
        // Symmetry alone leaves no rigid mode here (x fixed on the left, y on the bottom),
        // but the static solver asks for a fixed patch only at the scene level.
        SolverControls c;
        c.tolerance = 1e-13;
        c.maxOuter = 20000;
        DisplacementSolver solver(mesh, mat, std::move(bcs), TimeScheme{Scheme::euler, 1}, c);
        REQUIRE(solver.solveSteady().converged);
        double worst = 0;
        for (int i = 0; i < mesh.nCells(); ++i) {
            Vec2 x = mesh.C[i], exact(s0 * x.x() / Ep, -nup * s0 * x.y() / Ep);
            worst = std::max(worst, (solver.D().cells[i] - exact).norm());
        }
        INFO("plane " << planeName(plane) << ": max error " << worst << " m on u_max = " << s0 * L / Ep);
        CHECK(worst < 1e-9 * s0 * L / Ep);
        std::vector<Tensor2> sig = solver.stress();
        for (const Tensor2& s : sig) {
            CHECK(s(0, 0) == Approx(s0).epsilon(1e-8));
            CHECK(std::abs(s(1, 1)) < 1e-8 * s0);
            CHECK(std::abs(s(0, 1)) < 1e-8 * s0);
        }
    }
}

namespace {
// Pure bending of a beam [0, L] x [-c, c] by a moment M (plane stress):
//   sigma_xx = -M y / I,   u = -M x y / (E I),   v = M (x^2 + nu y^2) / (2 E I)
// (Timoshenko & Goodier, art. 21), per unit depth, I = (2c)^3 / 12.
double bendingError(int nx, int ny) {
    Elasticity mat{1e9, 0.25, 1000, Plane::stress};
    const double L = 4, c = 0.5, I = std::pow(2 * c, 3) / 12, M = 1e6;
    auto exact = [=](const Vec2& x) {
        return Vec2(-M * x.x() * x.y() / (mat.E * I), M * (x.x() * x.x() + mat.nu * x.y() * x.y()) / (2 * mat.E * I));
    };
    Mesh mesh = rectangleMesh(0, -c, L, 2 * c, nx, ny, 1.0);
    DisplacementBCs bcs;
    bcs[0] = fixedBC(exact);
    bcs[1] = tractionBC([=](const Vec2& x, const Vec2&) { return Vec2(-M * x.y() / I, 0); });
    bcs[2] = tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 0); });
    bcs[3] = tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 0); });
    SolverControls ctl;
    ctl.tolerance = 1e-12;
    ctl.maxOuter = 100000;
    DisplacementSolver solver(mesh, mat, std::move(bcs), TimeScheme{Scheme::euler, 1}, ctl);
    REQUIRE(solver.solveSteady().converged);
    double e2 = 0, vol = 0;
    for (int i = 0; i < mesh.nCells(); ++i) {
        e2 += (solver.D().cells[i] - exact(mesh.C[i])).squaredNorm() * mesh.V[i];
        vol += mesh.V[i];
    }
    return std::sqrt(e2 / vol) / exact(Vec2(L, 0)).norm();
}
}  // namespace

TEST_CASE("pure bending: second-order convergence to the exact solution", "[static][exact][order]") {
    double e1 = bendingError(16, 4), e2 = bendingError(32, 8), e3 = bendingError(64, 16);
    double p1 = observedOrder(e1, e2), p2 = observedOrder(e2, e3);
    INFO("relative L2 errors " << e1 << " " << e2 << " " << e3 << ", orders " << p1 << " " << p2);
    CHECK(e1 < 0.1);  // 4 cells through the thickness
    CHECK(p1 >= 1.8);
    CHECK(p2 >= 1.8);
}
