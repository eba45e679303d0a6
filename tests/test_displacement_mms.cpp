// Second-order accuracy in space of the finite-volume operators and of the
// displacement formulation, by a manufactured solution, on an orthogonal
// and on a skewed grid, with fixed and traction boundaries.
#include "formulations/displacement_solver.hpp"
#include "manufactured.hpp"
#include "catch.hpp"
#include <cmath>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

namespace {

// L2 (volume-weighted) norm of the error of the cell-centre displacement.
double mmsError(int n, double skew, bool withTraction) {
    test::Manufactured mms{Elasticity{1.0, 0.3, 1.0, Plane::strain}};
    Mesh mesh = rectangleMesh(0, 0, 1, 1, n, n, 1.0, skew);
    auto exact = [mms](const Vec2& x) { return mms.D(x); };
    DisplacementBCs bcs = mms.boundaries(withTraction);
    SolverControls controls;
    controls.tolerance = 1e-11;
    controls.maxOuter = 5000;
    DisplacementSolver solver(mesh, mms.mat, std::move(bcs), TimeScheme{Scheme::euler, 1.0}, controls,
                              atCellCentres(mesh, [mms](const Vec2& x, double) { return mms.bodyForce(x); }));
    StepInfo info = solver.solveSteady();
    REQUIRE(info.converged);
    double e2 = 0, vol = 0;
    for (int i = 0; i < mesh.nCells(); ++i) {
        e2 += (solver.D().cells[i] - exact(mesh.C[i])).squaredNorm() * mesh.V[i];
        vol += mesh.V[i];
    }
    return std::sqrt(e2 / vol);
}

// Orders between n0, 2n0 and 4n0 cells a side.
void checkOrder(double skew, bool withTraction, int n0) {
    double e1 = mmsError(n0, skew, withTraction), e2 = mmsError(2 * n0, skew, withTraction),
           e3 = mmsError(4 * n0, skew, withTraction);
    double p1 = observedOrder(e1, e2), p2 = observedOrder(e2, e3);
    INFO("errors " << e1 << " " << e2 << " " << e3 << "  orders " << p1 << " " << p2);
    CHECK(p1 >= 1.8);
    CHECK(p2 >= 1.8);
}

}  // namespace

TEST_CASE("displacement MMS: second order on an orthogonal grid, fixed boundaries", "[mms][order]") {
    checkOrder(0.0, false, 8);
}
TEST_CASE("displacement MMS: second order on an orthogonal grid, traction boundaries", "[mms][order]") {
    checkOrder(0.0, true, 8);
}
TEST_CASE("displacement MMS: second order on a skewed grid, fixed boundaries", "[mms][order]") {
    checkOrder(0.06, false, 12);  // cells skewed by up to ~20 degrees: asymptotic from ~12 cells
}
TEST_CASE("displacement MMS: second order on a skewed grid, traction boundaries", "[mms][order]") {
    checkOrder(0.06, true, 12);
}
