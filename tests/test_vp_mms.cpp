// Second-order accuracy in space of the velocity-pressure formulation with
// traction boundaries, for each pressure closure there, by the manufactured
// solution of the displacement tests (tests/manufactured.hpp): the static
// problem div(dev sigma) - grad p + f = 0, p = -K div D, is the same
// equilibrium, so the same body force and tractions hold.
#include "manufactured.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include "catch.hpp"
#include <cmath>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

namespace {

// L2 (volume-weighted) errors of the cell displacement and pressure.
struct Errors { double D, p; };
Errors vpMmsError(int n, double skew, PressureBC closure) {
    test::Manufactured mms{Elasticity{1.0, 0.3, 1.0, Plane::strain}};
    Mesh mesh = rectangleMesh(0, 0, 1, 1, n, n, 1.0, skew);
    auto exact = [mms](const Vec2& x) { return mms.D(x); };
    DisplacementBCs bcs = mms.boundaries(true);  // left and bottom fixed, right and top traction
    SolverControls controls;
    controls.pressureBC = closure;
    controls.strategy = Strategy::coupled;
    VelocityPressureSolver solver(mesh, mms.mat, std::move(bcs), TimeScheme{Scheme::euler, 1.0}, controls,
                                  atCellCentres(mesh, [mms](const Vec2& x, double) { return mms.bodyForce(x); }));
    REQUIRE(solver.solveSteady().converged);
    const double K = mms.mat.pressureModulus();
    double eD = 0, ep = 0, vol = 0;
    for (int i = 0; i < mesh.nCells(); ++i) {
        eD += (solver.D().cells[i] - exact(mesh.C[i])).squaredNorm() * mesh.V[i];
        ep += std::pow(solver.p().cells[i] + K * mms.gradD(mesh.C[i]).trace(), 2) * mesh.V[i];
        vol += mesh.V[i];
    }
    return {std::sqrt(eD / vol), std::sqrt(ep / vol)};
}

}  // namespace

TEST_CASE("velocity-pressure MMS with traction boundaries: second order in D for every closure", "[vp][mms][order]") {
    for (double skew : {0.0, 0.06})
        for (PressureBC closure : {PressureBC::cellPressure, PressureBC::tractionBalance, PressureBC::normalMomentum}) {
            const int n0 = skew > 0 ? 12 : 8;
            const Errors a = vpMmsError(n0, skew, closure), b = vpMmsError(2 * n0, skew, closure),
                         c = vpMmsError(4 * n0, skew, closure);
            const double o1 = observedOrder(a.D, b.D), o2 = observedOrder(b.D, c.D);
            INFO(pressureBCName(closure) << ", skew " << skew << ": D errors " << a.D << " " << b.D << " " << c.D << " orders " << o1
                                         << " " << o2 << "; p errors " << a.p << " " << b.p << " " << c.p << " orders "
                                         << observedOrder(a.p, b.p) << " " << observedOrder(b.p, c.p));
            CHECK(o1 >= 1.8);  // measured 1.91-2.06
            CHECK(o2 >= 1.8);  // measured 1.97-2.04
            // The pressure: first order in the boundary cells (their p carries
            // the closure's O(h) boundary error), so 1.5 in L2 over the layer
            // they form; measured 1.54-1.84.
            CHECK(observedOrder(b.p, c.p) >= 1.4);
        }
}
