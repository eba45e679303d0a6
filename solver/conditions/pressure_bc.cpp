// "pressure": a fluid boundary where the pressure is given (an outlet, a
// loaded free surface, a pressure pulse): the traction -p n on the face.  On
// the velocity-pressure unknowns this is the traction condition with that
// target, so the scene's pressure_bc closes it as any traction face.  A side of
// this type must touch a fluid; the solid faces it also crosses (a pipe's end
// ring beside the liquid's inlet) take the same traction (scene.cpp, checkFluids).
#include "conditions/boundary_types.hpp"
#include <cmath>

namespace unifsi {

// Scene keys: pressure p (Pa, required), history (how p varies in time).
const BoundaryType& pressureBoundary() {
    static const BoundaryType t{
        "pressure",
        [](BoundaryKeys& k, BoundarySpec& b) {
            b.pressure = k.number("pressure");
            if (std::abs(b.pressure) > k.maxLoad)
                k.fail("pressure", "is more than 1000 times the largest modulus (" + messageNumber(k.maxLoad) +
                                       " Pa): far outside the linear (acoustic) range");
            k.history(b.history);
        },
        [](const BoundarySpec& b) {
            const double p = b.pressure;
            return tractionBC([p](const Vec2&, const Vec2& n) { return Vec2(-p * n); }, b.history);
        },
        Constraint::none, false, SideMedium::fluid};
    return t;
}

}  // namespace unifsi
