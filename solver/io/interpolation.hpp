// Cell values to points: the probes, and the mesh nodes that the VTK files
// carry (ParaView's Warp By Vector moves the nodes by their displacement).
//
// A finite-volume run knows a value per cell, its gradient, and a value per
// boundary face.  Inside the domain a point takes the owner cell's linear
// reconstruction; on the boundary it takes the boundary face values, so that
// what a condition imposes holds exactly there: a point on a fixed side has
// the prescribed displacement, one on a symmetry plane no normal displacement.
#pragma once
#include "conditions/boundary_types.hpp"
#include "core/formulation.hpp"
#include "media/material.hpp"
#include <functional>
#include <array>

namespace unifsi {

// What a side imposes on the displacement at its points.

// The displacement at x, a point of cell `cell` (after form.prepareOutput()):
// on a fixed or symmetry side, the face value with the side's constraint;
// elsewhere the cell's linear reconstruction.
Vec2 pointDisplacement(const Mesh& mesh, const Formulation& form, const Constraints& sides, int cell, const Vec2& x);

// The displacement at every node, index i + (nx+1) j (mesh.hpp): the mean of
// the adjacent cells' linear reconstructions inside; on the boundary, the
// mean of the adjacent boundary faces' values moved to the node by the owner
// cell's gradient, then the sides' constraints (fixed first, then symmetry).
// Exact for a linear field.
std::vector<Vec2> nodeDisplacements(const Mesh& mesh, const Formulation& form, const Constraints& sides);

// A cell field at x in cell `cell`: the cell value plus a least-squares
// gradient over the structured neighbours (the eight around it, or fewer at
// the boundary) -- second order for a smooth field.  For fields with no
// boundary values (stresses, pressure, velocity).
double pointValue(const Mesh& mesh, const std::vector<double>& f, int cell, const Vec2& x);

// The boundary face of `cell` whose line holds x, or -1.
int boundaryFaceAt(const Mesh& mesh, int cell, const Vec2& x);
// The face of `cell` on side `side`, or -1 if the cell does not touch it.
int boundaryFaceOn(const Mesh& mesh, int cell, Side side);

// The stress at x on boundary face `face` of a side where the traction
// t(x, n) is imposed, on a solid of law `law` (planar):  sigma n = t exactly,
// and the strain along the side from the boundary faces' displacements
// differenced along it (second order: a cell's own stress, from its Gauss
// gradient, is first order there), Hooke's law closing the rest:
//   sigma_nn = t.n,  sigma_nt = t.s,  eps_ss = s.dD/ds,
//   sigma_ss = (lambda + 2 mu) eps_ss + lambda eps_nn,  eps_nn = (sigma_nn - lambda eps_ss)/(lambda + 2 mu),
// (n the outward normal, s the tangent; lambda the plane-stress one in plane
// stress).  Between two face centres the linear interpolation of theirs.
// szz: nu (sigma_nn + sigma_ss) in plane strain, 0 in plane stress.
void tractionSideStress(const Mesh& mesh, const VectorField& D, const Elasticity& law, int face, const Vec2& x,
                        const std::function<Vec2(const Vec2& x, const Vec2& n)>& traction, Tensor2& sigma, double& szz);

}  // namespace unifsi
