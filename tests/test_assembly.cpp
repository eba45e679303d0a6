// Assemble-once / update-sources (Assemble, fvmatrix.hpp): a segregated loop
// writes a term's coefficients at its first loop for a time step and scheme and
// only its sources later.  The reference is the whole assembly for the same
// fields: a matrix that holds coefficients from another field's whole assembly
// and then takes this field's sources alone must equal it exactly (the same
// floating-point operations in the same order: tolerance zero), on a
// non-orthogonal mesh where the Laplacian's sources carry the deferred
// correction.
#include "fv/fvmatrix.hpp"
#include "fv/operators.hpp"
#include "catch.hpp"

using namespace unifsi;

namespace {
const Mesh& skewed() {
    static const Mesh m = rectangleMesh(0, 0, 2, 1, 8, 5, 1.0, 0.1);
    return m;
}

// A smooth field, its gradient and Dirichlet boundary coefficients for it; a
// picks the field (the coefficients bc.internal do not depend on it).
struct Sample {
    std::vector<Vec2> grad;
    BoundaryCoeffs<double> bc;
    History<double> hist;
    History<Vec2> D, V;
};
Sample sample(const Mesh& m, double a) {
    Sample s;
    for (int i = 0; i < m.nCells(); ++i) {
        const Vec2& c = m.C[i];
        s.grad.emplace_back(a * std::cos(c.x()), 2 * a * c.y());
        s.hist.old.push_back(a * c.x());
        s.hist.oldOld.push_back(a * c.y());
        s.D.old.emplace_back(a * c.x(), c.y());
        s.D.oldOld.emplace_back(c.y(), a * c.x());
        s.V.old.emplace_back(a, c.x() * c.y());
        s.V.oldOld.emplace_back(c.x(), a);
    }
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        const double dn = m.d[f].norm();
        s.bc.internal.push_back(-1.0 / dn);
        s.bc.boundary.push_back(a * std::sin(m.Cf[f].x()) / dn);
    }
    return s;
}

template <class T>
void requireEqual(const FvMatrix<T>& a, const FvMatrix<T>& b) {
    REQUIRE(a.diag == b.diag);
    REQUIRE(a.off == b.off);
    REQUIRE(a.lower == b.lower);
    REQUIRE(a.source == b.source);
}
}  // namespace

TEST_CASE("assembling the sources alone into kept coefficients equals the whole assembly", "[assembly]") {
    const Mesh& m = skewed();
    REQUIRE(m.nonOrthogonal());
    const Sample first = sample(m, 0.3), now = sample(m, 1.7);
    std::vector<double> Gamma(m.nFaces());
    for (int f = 0; f < m.nFaces(); ++f) Gamma[f] = 1.0 + m.Cf[f].x();

    SECTION("laplacian, with its deferred non-orthogonal correction") {
        FvMatrix<double> whole(m), kept(m);
        fvm::laplacian(m, Gamma, now.grad, now.bc, whole);
        fvm::laplacian(m, Gamma, first.grad, first.bc, kept);
        REQUIRE(kept.source != whole.source);  // the fields differ: so must the sources
        fvm::laplacian(m, Gamma, now.grad, now.bc, kept, Assemble::sourcesOnly);
        requireEqual(kept, whole);
    }
    SECTION("ddt and d2dt2 for BDF2") {
        const TimeScheme s{Scheme::bdf2, 1e-3};
        FvMatrix<Vec2> whole(m), kept(m);
        fvm::ddt(m, 2.0, s, now.V, whole);
        fvm::ddt(m, 2.0, s, first.V, kept);
        fvm::ddt(m, 2.0, s, now.V, kept, Assemble::sourcesOnly);
        requireEqual(kept, whole);
        FvMatrix<Vec2> whole2(m), kept2(m);
        fvm::d2dt2(m, 2.0, s, now.D, now.V, whole2);
        fvm::d2dt2(m, 2.0, s, first.D, first.V, kept2);
        fvm::d2dt2(m, 2.0, s, now.D, now.V, kept2, Assemble::sourcesOnly);
        requireEqual(kept2, whole2);
    }
    SECTION("the arithmetic of a pressure equation: Sp, scale, add, assign, substitute") {
        // psi p - h laplacian(p), then substituted p = p0 + s q, as the velocity-pressure loop builds it
        const std::vector<double> psi(m.nCells(), 3.0);
        auto build = [&](const Sample& x, Assemble what, FvMatrix<double>& eqn, FvMatrix<double>& lap,
                         FvMatrix<double>& copy, FvMatrix<double>& sub) {
            fvm::Sp<double>(m, psi, eqn, what);
            fvm::laplacian(m, Gamma, x.grad, x.bc, lap, what);
            lap.scale(0.5, what);
            eqn.add(lap, -1.0, what);
            copy.assign(eqn, what);
            copy += x.hist.old;
            eqn.substitute(x.hist.oldOld, 0.25, sub, what);
        };
        FvMatrix<double> e1(m), l1(m), c1(m), s1(m), e2(m), l2(m), c2(m), s2(m);
        build(now, Assemble::whole, e1, l1, c1, s1);
        build(first, Assemble::whole, e2, l2, c2, s2);
        build(now, Assemble::sourcesOnly, e2, l2, c2, s2);
        requireEqual(e2, e1);
        requireEqual(c2, c1);
        requireEqual(s2, s1);
    }
    SECTION("sourcesOnly leaves the coefficients alone") {
        FvMatrix<double> kept(m);
        fvm::laplacian(m, Gamma, first.grad, first.bc, kept);
        const std::vector<double> diag = kept.diag, off = kept.off;
        kept.clear(Assemble::sourcesOnly);
        kept.scale(-2.0, Assemble::sourcesOnly);
        REQUIRE(kept.diag == diag);
        REQUIRE(kept.off == off);
        for (double b : kept.source) REQUIRE(b == 0.0);
    }
}
