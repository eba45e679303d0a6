// "spring": an elastic support, a Winkler bed: the traction on the face is
// t = -k (D_b - D0), k [Pa/m] the bed's stiffness per unit area, D0 its rest
// position (a support moved to D0).  k -> 0 is a free surface, k -> infinity
// a fixed one.  With the velocity-pressure split, dev(sigma) n = t + pb n.
//
// As the traction condition, the boundary gradient keeps the owner's
// tangential derivatives and takes the normal derivative g = G_b n that
// balances the traction, now of the face's own displacement
// D_b = D_P' + g dn (D_P' the owner's value at the foot of the normal):
//   A g + b = -k (D_P' + g dn - D0) + pb n,  A = mu I + (mu+lambda) n n^T,
//   b = mu G_t^T n + lambda tr(G_t) n,
// so (A + k dn I) g = -k (D_P' - D0) - b + pb n.  In the compact normal
// gradient the part of g in D_P (component by component) is implicit, so
// that a stiff bed converges like a fixed side.
#include "conditions/boundary_types.hpp"
#include <Eigen/LU>

namespace unifsi {
namespace {

class SpringBC : public DisplacementBC {
public:
    SpringBC(double k, Vec2 rest) : k_(k), rest_(rest) {}
    const char* type() const override { return "spring"; }
    bool givesTraction() const override { return true; }
    Vec2 traction(const FaceGeometry&, const Vec2& Db) const override { return -k_ * (Db - rest_); }
    void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke& law, double pb, Vec2& Db,
                  Tensor2& Gb) const override {
        const Tensor2 I = Tensor2::Identity(), nn = g.n * g.n.transpose();
        const Tensor2 Gt = GP * (I - nn);
        const Vec2 foot = DP + Gt * g.d;  // = DP + GP (d - dn n)
        // (axisymmetric: the face's hoop strain (D_P',r + dn g_r)/r in the trace, with g, as traction_bc.cpp)
        const Vec2 b = law.mu * Gt.transpose() * g.n + law.lambda * (Gt.trace() + g.hoop(foot)) * g.n;
        Tensor2 M = law.mu * I + (law.mu + law.lambda) * nn + k_ * g.dn * I;
        if (g.r > 0) M += (law.lambda * g.dn / g.r) * g.n * Vec2(1, 0).transpose();
        const Vec2 gn = M.inverse() * (-k_ * (foot - rest_) - b + pb * g.n);
        Gb = Gt + gn * g.n.transpose();
        Db = foot + gn * g.dn;
    }
    // g depends on D_P through -(A + k dn I)^{-1} k D_P: its diagonal is implicit,
    // (A + k dn I)^{-1} = n n^T/(2mu + lambda + k dn) + (I - n n^T)/(mu + k dn).
    void snGrad(const FaceGeometry& g, const Vec2& DP, const Tensor2&, const Vec2&, const Tensor2& Gb, const Hooke& law,
                Vec2& internal, Vec2& boundary) const override {
        for (int c = 0; c < 2; ++c) {
            const double n2 = g.n[c] * g.n[c];
            internal[c] = -k_ * (n2 / (2 * law.mu + law.lambda + k_ * g.dn) + (1 - n2) / (law.mu + k_ * g.dn));
        }
        boundary = Gb * g.n - internal.cwiseProduct(DP);
    }

private:
    double k_;
    Vec2 rest_;
};

}  // namespace

std::unique_ptr<DisplacementBC> springBC(double stiffness, Vec2 rest) { return std::make_unique<SpringBC>(stiffness, rest); }

// Scene keys: stiffness k (Pa/m, > 0), rest [x, y] (m, default 0).
const BoundaryType& springBoundary() {
    static const BoundaryType t{
        "spring",
        [](BoundaryKeys& k, BoundarySpec& b) {
            b.stiffness = k.number("stiffness");
            if (!(b.stiffness > 0)) k.fail("stiffness", "must be > 0 Pa/m (a free side is \"traction\")");
            if (b.stiffness > 1e30) k.fail("stiffness", "must be at most 1e30 Pa/m (a rigid support is \"fixed\")");
            b.displacement = k.vec2("rest", Vec2(0, 0));
            if (b.displacement.norm() > k.maxDisplacement)
                k.fail("rest", "is more than 1000 times the domain's size (" + messageNumber(k.maxDisplacement) + " m)");
        },
        [](const BoundarySpec& b) { return springBC(b.stiffness, b.displacement); },
        Constraint::none, true, SideMedium::solid};
    return t;
}

}  // namespace unifsi
