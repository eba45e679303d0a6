// "fixed": a prescribed displacement D_b (a Dirichlet condition per component).
#include "conditions/boundary_types.hpp"

namespace unifsi {
namespace {

class FixedBC : public GivenValueBC {
public:
    explicit FixedBC(VectorOfPoint D) : D_(std::move(D)) {}
    const char* type() const override { return "fixed"; }
    Vec2 value(const FaceGeometry& g) const override { return D_(g.x); }
    // A displacement that does not change: the velocity is 0 (a no-slip wall).
    std::unique_ptr<DisplacementBC> rateCondition() const override {
        return fixedBC([](const Vec2&) { return Vec2(0, 0); });
    }

private:
    VectorOfPoint D_;
};

}  // namespace

std::unique_ptr<DisplacementBC> fixedBC(VectorOfPoint D) { return std::make_unique<FixedBC>(std::move(D)); }

// Scene key: displacement [Dx, Dy] (m, default 0: clamped).
const BoundaryType& fixedBoundary() {
    static const BoundaryType t{
        "fixed",
        [](BoundaryKeys& k, BoundarySpec& b) {
            b.displacement = k.vec2("displacement", Vec2(0, 0));
            if (b.displacement.norm() > k.maxDisplacement)
                k.fail("displacement", "is more than 1000 times the domain's size (" + messageNumber(k.maxDisplacement) + " m)");
        },
        [](const BoundarySpec& b) {
            const Vec2 D = b.displacement;
            return fixedBC([D](const Vec2&) { return D; });
        },
        Constraint::fixed, true};
    return t;
}

}  // namespace unifsi
