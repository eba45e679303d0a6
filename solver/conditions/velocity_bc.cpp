// "velocity": a wall moving with a given velocity V g(t) (a moving lid, the
// oscillating plate of a shear layer, an inlet): the displacement is V G(t),
// G the integral of the history's factor g, taken in closed form
// (LoadHistory::integral) rather than by the cells' trapezoidal rule; the
// velocity V g(t) is what a viscous stress sees (rateCondition).
#include "conditions/boundary_types.hpp"

namespace unifsi {
namespace {

class VelocityBC : public GivenValueBC {
public:
    VelocityBC(Vec2 V, LoadHistory h) : V_(V), history_(h) {}
    const char* type() const override { return "velocity"; }
    void setTime(double t) override { G_ = history_.integral(t); }
    bool timeDependent() const override { return V_.norm() > 0; }
    Vec2 value(const FaceGeometry&) const override { return G_ * V_; }
    // The velocity itself: a prescribed value V g(t)
    std::unique_ptr<DisplacementBC> rateCondition() const override {
        class Rate : public VelocityBC {
        public:
            using VelocityBC::VelocityBC;
            void setTime(double t) override { G_ = history_.factor(t); }
        };
        return std::make_unique<Rate>(V_, history_);
    }

protected:
    Vec2 V_;
    LoadHistory history_;
    double G_ = 0;  // G(t) of the step being solved (its factor g(t) for the rate condition)
};

}  // namespace

std::unique_ptr<DisplacementBC> velocityBC(Vec2 V, LoadHistory h) { return std::make_unique<VelocityBC>(V, h); }

// Scene keys: velocity [vx, vy] (m/s, required), history (how it varies in time; held by default).
const BoundaryType& velocityBoundary() {
    static const BoundaryType t{
        "velocity",
        [](BoundaryKeys& k, BoundarySpec& b) {
            b.velocity = k.vec2("velocity", Vec2(NAN, NAN));
            if (!std::isfinite(b.velocity.x())) k.fail("velocity", "is required: the wall's velocity [vx, vy] in m/s");
            k.history(b.history);
        },
        [](const BoundarySpec& b) { return velocityBC(b.velocity, b.history); },
        Constraint::none, true, SideMedium::any, /*axis*/ false, /*moves*/ true};
    return t;
}

}  // namespace unifsi
