// Boundary conditions of the displacement formulation, selected by name in
// the scene: "fixed" (given displacement), "traction" (given traction vector;
// zero for a free surface) and "symmetry" (no normal displacement, no shear).
//
// Each condition answers two questions for a boundary face, from the owner
// cell's value D_P and gradient G_P:
//  - evaluate():  the boundary value D_b and the boundary gradient G_b (used
//    by the Gauss gradient and by the explicit stress on the face), for the
//    Hooke-type stress `law` and an extra normal stress -pb I on the face
//    (the pressure of the velocity-pressure formulation; 0 otherwise);
//  - snGrad():    how the compact normal gradient of the implicit Laplacian
//    depends on D_P (see BoundaryCoeffs in operators.hpp).
#pragma once
#include "material.hpp"
#include "mesh.hpp"
#include <functional>
#include <memory>

namespace unifsi {

struct FaceGeometry {
    Vec2 x;    // face centre
    Vec2 n;    // outward unit normal
    Vec2 d;    // face centre - owner centre
    double dn; // d . n
    static FaceGeometry of(const Mesh& m, int f);
};

class DisplacementBC {
public:
    virtual ~DisplacementBC() = default;
    virtual const char* type() const = 0;
    // The prescribed traction on a traction face (zero vector elsewhere).
    virtual Vec2 traction(const FaceGeometry&) const { return Vec2::Zero(); }
    virtual void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke& law, double pb,
                          Vec2& Db, Tensor2& Gb) const = 0;
    virtual void snGrad(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2& Db,
                        const Tensor2& Gb, Vec2& internal, Vec2& boundary) const = 0;
};

using VectorOfPoint = std::function<Vec2(const Vec2& x)>;
using TractionOfPoint = std::function<Vec2(const Vec2& x, const Vec2& n)>;
using BodyForce = std::function<Vec2(const Vec2& x, double t)>;  // per unit volume

std::unique_ptr<DisplacementBC> fixedBC(VectorOfPoint displacement);
std::unique_ptr<DisplacementBC> tractionBC(TractionOfPoint traction);
std::unique_ptr<DisplacementBC> symmetryBC();

// Boundary gradient whose normal derivative is (Db - D_P')/dn, D_P' being
// D_P moved to the foot of the face normal (the non-orthogonal correction),
// and whose tangential derivatives are the owner cell's.
Tensor2 gradientWithNormalDerivative(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2& Db);

using DisplacementBCs = std::array<std::unique_ptr<DisplacementBC>, 4>;  // by Side

}  // namespace unifsi
