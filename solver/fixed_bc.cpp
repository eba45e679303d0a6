// "fixed": a prescribed displacement D_b (a Dirichlet condition per component).
#include "displacement_bc.hpp"

namespace unifsi {
namespace {

class FixedBC : public DisplacementBC {
public:
    explicit FixedBC(VectorOfPoint D) : D_(std::move(D)) {}
    const char* type() const override { return "fixed"; }
    void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke&, double, Vec2& Db,
                  Tensor2& Gb) const override {
        Db = D_(g.x);
        Gb = gradientWithNormalDerivative(g, DP, GP, Db);
    }
    // snGrad = (D_b - D_P')/dn with D_P' = D_P + G_P (d - dn n): implicit in D_P.
    void snGrad(const FaceGeometry& g, const Vec2&, const Tensor2& GP, const Vec2& Db, const Tensor2&,
                Vec2& internal, Vec2& boundary) const override {
        internal = Vec2::Constant(-1.0 / g.dn);
        boundary = (Db - GP * (g.d - g.dn * g.n)) / g.dn;
    }

private:
    VectorOfPoint D_;
};

}  // namespace

std::unique_ptr<DisplacementBC> fixedBC(VectorOfPoint D) { return std::make_unique<FixedBC>(std::move(D)); }

}  // namespace unifsi
