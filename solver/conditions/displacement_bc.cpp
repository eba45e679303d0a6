#include "conditions/displacement_bc.hpp"
#include <algorithm>
#include <cmath>

namespace unifsi {

double LoadHistory::factor(double t) const {
    switch (kind) {
        case Kind::ramp: return duration > 0 ? std::min(1.0, std::max(0.0, t / duration)) : 1.0;
        case Kind::removed: return t < at ? 1.0 : 0.0;
        case Kind::harmonic: return std::sin(2 * M_PI * frequency * t + phase);
        case Kind::pulse: return t < duration ? std::pow(std::sin(M_PI * t / duration), 2) : 0.0;
        case Kind::held: break;
    }
    return 1.0;
}

double LoadHistory::integral(double t) const {
    if (t <= 0) return 0.0;
    switch (kind) {
        case Kind::ramp: return duration > 0 && t < duration ? 0.5 * t * t / duration : t - 0.5 * duration;
        case Kind::removed: return std::min(t, at);
        case Kind::harmonic: {
            const double w = 2 * M_PI * frequency;
            return (std::cos(phase) - std::cos(w * t + phase)) / w;
        }
        case Kind::pulse: {
            const double s = std::min(t, duration);
            return 0.5 * s - duration / (4 * M_PI) * std::sin(2 * M_PI * s / duration);
        }
        case Kind::held: break;
    }
    return t;
}

void GivenValueBC::evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke&, double, Vec2& Db,
                            Tensor2& Gb) const {
    Db = value(g);
    Gb = gradientWithNormalDerivative(g, DP, GP, Db);
}

// snGrad = (D_b - D_P')/dn with D_P' = D_P + G_P (d - dn n): implicit in D_P.
void GivenValueBC::snGrad(const FaceGeometry& g, const Vec2&, const Tensor2& GP, const Vec2& Db, const Tensor2&, const Hooke&,
                          Vec2& internal, Vec2& boundary) const {
    internal = Vec2::Constant(-1.0 / g.dn);
    boundary = (Db - GP * (g.d - g.dn * g.n)) / g.dn;
}

std::unique_ptr<DisplacementBC> DisplacementBC::rateCondition() const {
    return tractionBC([](const Vec2&, const Vec2&) { return Vec2(0, 0); });
}

FaceGeometry FaceGeometry::of(const Mesh& m, int f) {
    FaceGeometry g;
    g.x = m.Cf[f];
    g.n = m.Sf[f] / m.magSf[f];
    g.d = m.d[f];
    g.dn = g.d.dot(g.n);
    if (m.axisymmetric()) g.r = Mesh::radius(g.x);
    return g;
}

Tensor2 gradientWithNormalDerivative(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2& Db) {
    Vec2 DPfoot = DP + GP * (g.d - g.dn * g.n);
    Vec2 dDdn = (Db - DPfoot) / g.dn;
    return GP + (dDdn - GP * g.n) * g.n.transpose();
}

}  // namespace unifsi
