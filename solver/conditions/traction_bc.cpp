// "traction": a prescribed traction t = sigma n on the face (t = 0: free).
// With the velocity-pressure split the Hooke-type law is the deviatoric part
// and the pressure pb on the face is added to the target: dev(sigma) n = t + pb n.
//
// The boundary gradient keeps the owner cell's tangential derivatives and
// takes the normal derivative g = G_b n that makes sigma(G_b) n = t exactly:
// with G_b = G_t + g n^T (G_t n = 0),
//   sigma n = mu g + mu G_t^T n + (mu+lambda)(n.g) n + lambda tr(G_t) n = t,
// so [mu I + (mu+lambda) n n^T] g = t - mu G_t^T n - lambda tr(G_t) n, whose
// inverse is (I - n n^T)/mu + n n^T/(2mu+lambda).  The face force is then t|S|.
#include "conditions/boundary_types.hpp"
#include <Eigen/LU>

namespace unifsi {
namespace {

class TractionBC : public DisplacementBC {
public:
    TractionBC(TractionOfPoint t, LoadHistory h) : t_(std::move(t)), history_(h) {}
    const char* type() const override { return "traction"; }
    void setTime(double t) override { factor_ = history_.factor(t); }
    bool timeDependent() const override { return !history_.constant(); }
    bool givesTraction() const override { return true; }
    Vec2 traction(const FaceGeometry& g, const Vec2& = Vec2::Zero()) const override { return factor_ * t_(g.x, g.n); }
    void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke& law, double pb, Vec2& Db,
                  Tensor2& Gb) const override {
        const Tensor2 nn = g.n * g.n.transpose();
        const Tensor2 Gt = GP * (Tensor2::Identity() - nn);
        const double mu = law.mu, lambda = law.lambda;
        Vec2 rhs = traction(g) + pb * g.n - mu * Gt.transpose() * g.n - lambda * Gt.trace() * g.n;
        Vec2 gn;
        // Axisymmetric: the hoop strain D_b,r/r of the face joins the trace,
        // with D_b = D_P' + g dn (D_P' = D_P + G_t d): lambda (D_P',r + dn g_r)/r
        // taken with g (lagged instead, the segregated loop of the sphere did
        // not converge from nu = 0.3 on).  That system's determinant is A's
        // times 1 + lambda dn n_r / (r (2mu + lambda)), which vanishes on a
        // bore narrower than about a cell's depth (n_r < 0, r ~ dn): there the
        // hoop strain is taken at D_P' (lagged).
        const double coupling = g.r > 0 ? lambda * g.dn * g.n.x() / (g.r * (2.0 * mu + lambda)) : 0.0;
        if (g.r > 0 && 1.0 + coupling > 0.5) {
            const Vec2 foot = DP + Gt * g.d;
            const Tensor2 M = mu * Tensor2::Identity() + (mu + lambda) * nn + (lambda * g.dn / g.r) * g.n * Vec2(1, 0).transpose();
            gn = M.inverse() * (rhs - lambda * foot.x() / g.r * g.n);
        } else {
            if (g.r > 0) rhs -= lambda * g.hoop(DP + Gt * g.d) * g.n;
            gn = (Tensor2::Identity() - nn) * rhs / mu + nn * rhs / (2.0 * mu + lambda);
        }
        Gb = Gt + gn * g.n.transpose();
        Db = DP + Gb * g.d;
    }
    // A gradient condition: nothing implicit, the normal gradient is G_b n.
    void snGrad(const FaceGeometry& g, const Vec2&, const Tensor2&, const Vec2&, const Tensor2& Gb, const Hooke&,
                Vec2& internal, Vec2& boundary) const override {
        internal = Vec2::Zero();
        boundary = Gb * g.n;
    }

private:
    TractionOfPoint t_;
    LoadHistory history_;
    double factor_ = 1.0;  // g(t) of the step being solved (1: the static solve)
};

}  // namespace

std::unique_ptr<DisplacementBC> tractionBC(TractionOfPoint t, LoadHistory h) {
    return std::make_unique<TractionBC>(std::move(t), h);
}

// Scene keys: traction [tx, ty] (Pa, default 0: free), pressure p (Pa, t = traction - p n), history.
const BoundaryType& tractionBoundary() {
    static const BoundaryType t{
        "traction",
        [](BoundaryKeys& k, BoundarySpec& b) {
            b.traction = k.vec2("traction", Vec2(0, 0));
            b.pressure = k.number("pressure", 0.0);
            if (b.traction.norm() > k.maxLoad)
                k.fail("traction", "is more than 1000 times E (" + messageNumber(k.maxLoad) + " Pa): far outside small-strain elasticity");
            if (std::abs(b.pressure) > k.maxLoad)
                k.fail("pressure", "is more than 1000 times E (" + messageNumber(k.maxLoad) + " Pa): far outside small-strain elasticity");
            k.history(b.history);
        },
        [](const BoundarySpec& b) {
            const Vec2 t = b.traction;
            const double p = b.pressure;
            return tractionBC([t, p](const Vec2&, const Vec2& n) { return Vec2(t - p * n); }, b.history);
        },
        Constraint::none, false, SideMedium::solid, /*axis*/ false, /*moves*/ false,
        /*givenTraction*/ true};
    return t;
}

}  // namespace unifsi
