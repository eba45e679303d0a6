#include "conditions/boundary_types.hpp"
#include <cstdio>
#include <stdexcept>

namespace unifsi {

std::string messageNumber(double x, int digits) {
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", digits, x);
    return b;
}

const std::vector<BoundaryType>& boundaryTypes() {
    static const std::vector<BoundaryType> types = {fixedBoundary(), tractionBoundary(), symmetryBoundary(),
                                                    springBoundary(), pressureBoundary(),
                                                    velocityBoundary(), zeroGradientBoundary(), axisBoundary()};
    return types;
}

const BoundaryType& boundaryType(const std::string& name) {
    for (const auto& t : boundaryTypes())
        if (name == t.name) return t;
    throw std::logic_error("no boundary condition \"" + name + "\"");
}

bool loadsSide(const BoundarySpec& side) { return boundaryType(side.type).make(side)->givesTraction(); }

}  // namespace unifsi
