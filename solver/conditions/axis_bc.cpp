// "axis": the axis r = 0 of an axisymmetric mesh (mesh.geometry
// "axisymmetric").  A body of revolution has no radial displacement there and
// no shear across it (u_r = 0, du_z/dr = 0): the symmetry condition about the
// plane the side lies in, which the axis is in the (r, z) plane.  Its faces
// have no area (2 pi r = 0), so it carries no flux: the condition only keeps
// the boundary values the gradient and the output read consistent.  The
// scene reader requires it on the side that lies on the axis and refuses it
// on any other.
#include "conditions/boundary_types.hpp"

namespace unifsi {

// No scene keys.
const BoundaryType& axisBoundary() {
    static const BoundaryType t{"axis", [](BoundaryKeys&, BoundarySpec&) {},
                                [](const BoundarySpec&) { return symmetryBC(); }, Constraint::symmetry, false, SideMedium::any, /*axis*/ true};
    return t;
}

}  // namespace unifsi
