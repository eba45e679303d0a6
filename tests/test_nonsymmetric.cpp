// The non-symmetric path of FvMatrix and LinearSolver (issue 18: what a
// fluid's convection or a one-sided closure needs), on steady 1D
// convection-diffusion u phi' = Gamma phi'' on [0, 1], phi(0) = 0,
// phi(1) = 1: phi = (exp(Pe x) - 1)/(exp(Pe) - 1), Pe = u/Gamma.  Upwind
// convection is first order: the error must halve with the cell size.
#include "fv/fvmatrix.hpp"
#include "fv/operators.hpp"
#include "catch.hpp"
#include <cmath>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

namespace {
struct Solved { double maxError, residual; std::vector<double> phi; };

Solved convectionDiffusion(int n, double Pe, LinearMethod method) {
    const Mesh m = rectangleMesh(0, 0, 1, 0.1, n, 1, 1.0);
    const double u = 1.0, Gamma = u / Pe;
    // Face fluxes u.S; boundary values 0 (left), 1 (right), zero gradient top and bottom.
    std::vector<double> F(m.nFaces());
    for (int f = 0; f < m.nFaces(); ++f) F[f] = Vec2(u, 0).dot(m.Sf[f]);
    ScalarField phi;
    phi.cells.assign(m.nCells(), 0.0);
    phi.boundary.assign(m.nBoundaryFaces(), 0.0);
    BoundaryCoeffs<double> bc;
    bc.internal.assign(m.nBoundaryFaces(), 0.0);
    bc.boundary.assign(m.nBoundaryFaces(), 0.0);
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        const int b = f - m.nInternalFaces();
        const Side s = m.sideOfFace(f);
        if (s != Side::left && s != Side::right) continue;
        const double value = s == Side::right ? 1.0 : 0.0, dn = std::abs(m.d[f].x());
        phi.boundary[b] = value;
        bc.internal[b] = -1.0 / dn;
        bc.boundary[b] = value / dn;
    }
    const std::vector<double> Gf(m.nFaces(), Gamma);
    const std::vector<Vec2> noGradient(m.nCells(), Vec2::Zero());
    FvMatrix<double> eqn = fvm::div(m, F, phi) - fvm::laplacian<double>(m, Gf, noGradient, bc);
    REQUIRE_FALSE(eqn.symmetric());
    std::vector<LinearSolver> solvers;
    solvers.emplace_back(method, 1e-13);
    eqn.solve(phi.cells, solvers);
    Solved s{0, 0, phi.cells};
    for (int i = 0; i < m.nCells(); ++i) {
        const double x = m.C[i].x(), exact = (std::exp(Pe * x) - 1) / (std::exp(Pe) - 1);
        s.maxError = std::max(s.maxError, std::abs(phi.cells[i] - exact));
    }
    for (double r : eqn.residual(phi.cells)) s.residual = std::max(s.residual, std::abs(r));
    return s;
}
}  // namespace

TEST_CASE("non-symmetric matrices: upwind convection-diffusion, sparse LU and BiCGSTAB", "[nonsymmetric]") {
    const double Pe = 10;
    const Solved a = convectionDiffusion(40, Pe, LinearMethod::direct), b = convectionDiffusion(80, Pe, LinearMethod::direct),
                 c = convectionDiffusion(160, Pe, LinearMethod::direct);
    const double order = observedOrder(b.maxError, c.maxError);
    INFO("max error " << a.maxError << " " << b.maxError << " " << c.maxError << " (order " << order << "), residual " << c.residual);
    CHECK(order == Approx(1.0).margin(0.15));  // upwind: first order
    CHECK(c.maxError < 0.02);
    CHECK(c.residual < 1e-12);  // the LU solves its system
    // BiCGSTAB (the "cg" method's general path) solves the same system
    const Solved k = convectionDiffusion(160, Pe, LinearMethod::cg);
    double diff = 0;
    for (size_t i = 0; i < k.phi.size(); ++i) diff = std::max(diff, std::abs(k.phi[i] - c.phi[i]));
    INFO("BiCGSTAB against LU: " << diff);
    CHECK(diff < 1e-9);
}

TEST_CASE("non-symmetric path on a symmetric operator agrees with LDL^T", "[nonsymmetric]") {
    // A Laplacian made to carry its lower coefficients apart must give the
    // symmetric path's answer (to round-off), and sums keep them consistent.
    const Mesh m = rectangleMesh(0, 0, 1, 1, 12, 9, 1.0, 0.05);
    BoundaryCoeffs<double> bc;
    bc.internal.assign(m.nBoundaryFaces(), 0.0);
    bc.boundary.assign(m.nBoundaryFaces(), 0.0);
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        const int b = f - m.nInternalFaces();
        const double dn = m.d[f].dot(m.Sf[f]) / m.magSf[f];
        bc.internal[b] = -1.0 / dn;
        bc.boundary[b] = m.Cf[f].x() / dn;
    }
    const std::vector<double> G(m.nFaces(), 2.0);
    const std::vector<Vec2> noGradient(m.nCells(), Vec2::Zero());
    FvMatrix<double> sym = fvm::laplacian<double>(m, G, noGradient, bc) - fvm::Sp<double>(m, 3.0);
    FvMatrix<double> gen = sym;
    gen.makeNonSymmetric();
    FvMatrix<double> sum = fvm::Sp<double>(m, 1.0);
    sum += gen;  // symmetric + non-symmetric: non-symmetric, lower = its off
    sum -= fvm::Sp<double>(m, 1.0);
    REQUIRE_FALSE(sum.symmetric());
    for (size_t f = 0; f < sum.off.size(); ++f) REQUIRE(sum.lower[f] == sum.off[f]);
    std::vector<double> x1(m.nCells(), 0.0), x2 = x1;
    std::vector<LinearSolver> s1, s2;
    s1.emplace_back(LinearMethod::direct);
    s2.emplace_back(LinearMethod::direct);
    sym.solve(x1, s1);
    sum.solve(x2, s2);
    double diff = 0, scale = 0;
    for (size_t i = 0; i < x1.size(); ++i) diff = std::max(diff, std::abs(x1[i] - x2[i])), scale = std::max(scale, std::abs(x1[i]));
    INFO("LU against LDL^T: " << diff << " of " << scale);
    CHECK(diff < 1e-12 * scale);
}
