// "symmetry": no normal displacement and no shear traction.  The tangential
// displacement has zero normal gradient, so D_b = (I - n n^T) D_P', D_P' being
// D_P moved to the foot of the face normal.  In the compact normal gradient
// snGrad_i = -n_i (n . D_P')/dn, the part in D_P,i is implicit and the
// coupling to the other component is explicit (it vanishes on faces normal to
// an axis, the usual case).
#include "conditions/boundary_types.hpp"

namespace unifsi {
namespace {

class SymmetryBC : public DisplacementBC {
public:
    const char* type() const override { return "symmetry"; }
    double displacementFlux(const Vec2&, const Vec2&) const override { return 0.0; }  // no normal displacement
    void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke&, double, Vec2& Db,
                  Tensor2& Gb) const override {
        Vec2 foot = DP + GP * (g.d - g.dn * g.n);
        Db = foot - g.n * g.n.dot(foot);
        // The gradient of a field symmetric about the plane: the tangential
        // component varies only along it, the normal one only across it
        // (it is zero on the plane).  Then sigma n is normal: no shear.
        const Tensor2 T = Tensor2::Identity() - g.n * g.n.transpose();
        Gb = T * GP * T - (g.n.dot(foot) / g.dn) * g.n * g.n.transpose();
    }
    void snGrad(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2&, const Tensor2&, const Hooke&,
                Vec2& internal, Vec2& boundary) const override {
        Vec2 c = GP * (g.d - g.dn * g.n);
        for (int i = 0; i < 2; ++i) {
            int j = 1 - i;
            internal[i] = -g.n[i] * g.n[i] / g.dn;
            boundary[i] = -g.n[i] * (g.n[j] * DP[j] + g.n.dot(c)) / g.dn;
        }
    }
    std::unique_ptr<DisplacementBC> rateCondition() const override { return symmetryBC(); }  // a slip wall
};

}  // namespace

std::unique_ptr<DisplacementBC> symmetryBC() { return std::make_unique<SymmetryBC>(); }

// No scene keys.
const BoundaryType& symmetryBoundary() {
    static const BoundaryType t{"symmetry", [](BoundaryKeys&, BoundarySpec&) {},
                                [](const BoundarySpec&) { return symmetryBC(); }, Constraint::symmetry, false};
    return t;
}

}  // namespace unifsi
