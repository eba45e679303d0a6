#include "displacement_bc.hpp"

namespace unifsi {

FaceGeometry FaceGeometry::of(const Mesh& m, int f) {
    FaceGeometry g;
    g.x = m.Cf[f];
    g.n = m.Sf[f] / m.magSf[f];
    g.d = m.d[f];
    g.dn = g.d.dot(g.n);
    return g;
}

Tensor2 gradientWithNormalDerivative(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2& Db) {
    Vec2 DPfoot = DP + GP * (g.d - g.dn * g.n);
    Vec2 dDdn = (Db - DPfoot) / g.dn;
    return GP + (dDdn - GP * g.n) * g.n.transpose();
}

}  // namespace unifsi
