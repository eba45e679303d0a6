// "zero-gradient": no normal derivative, dD/dn = 0: the boundary value is the
// owner cell's moved along the side to the foot of the face normal,
// D_b = D_P + G_P (d - dn n), and the boundary gradient the cell's tangential
// one, G_b = G_P (I - n n^T), which gives the face its traction.  Not a physical
// condition but a statement that nothing varies across the side: it makes a
// layered, one-dimensional problem (a shear layer whose fields vary along the
// sides only) exact on a finite strip, as a periodic pair of sides would.
#include "conditions/boundary_types.hpp"

namespace unifsi {
namespace {

class ZeroGradientBC : public DisplacementBC {
public:
    const char* type() const override { return "zero-gradient"; }
    void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke&, double, Vec2& Db,
                  Tensor2& Gb) const override {
        Gb = GP * (Tensor2::Identity() - g.n * g.n.transpose());
        Db = DP + GP * (g.d - g.dn * g.n);
    }
    // A gradient condition: nothing implicit, the normal gradient is G_b n.
    void snGrad(const FaceGeometry& g, const Vec2&, const Tensor2&, const Vec2&, const Tensor2& Gb, const Hooke&,
                Vec2& internal, Vec2& boundary) const override {
        internal = Vec2::Zero();
        boundary = Gb * g.n;
    }
    std::unique_ptr<DisplacementBC> rateCondition() const override { return zeroGradientBC(); }
};

}  // namespace

std::unique_ptr<DisplacementBC> zeroGradientBC() { return std::make_unique<ZeroGradientBC>(); }

// No scene keys.
const BoundaryType& zeroGradientBoundary() {
    static const BoundaryType t{"zero-gradient", [](BoundaryKeys&, BoundarySpec&) {},
                                [](const BoundarySpec&) { return zeroGradientBC(); }, Constraint::none, false};
    return t;
}

}  // namespace unifsi
