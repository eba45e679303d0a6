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
#include "media/material.hpp"
#include "core/mesh.hpp"
#include <functional>
#include <memory>

namespace unifsi {

struct FaceGeometry {
    Vec2 x;    // face centre
    Vec2 n;    // outward unit normal
    Vec2 d;    // face centre - owner centre
    double dn; // d . n
    double r = 0;  // axisymmetric: the face's radius (0 in a planar mesh, and on the axis)
    // The hoop strain D_r / r a displacement D has at the face (0 when planar)
    double hoop(const Vec2& D) const { return r > 0 ? D.x() / r : 0.0; }
    static FaceGeometry of(const Mesh& m, int f);
};

// How a prescribed load varies in time (boundaries.<side>.history): the
// factor g(t) that multiplies it.  held: 1 from t = 0 on (the step load the
// paper applies); ramp: t/duration up to 1; removed: 1 before `at`, 0 from it
// on (at = 0: a body released from a loaded state); harmonic: sin(2 pi f t +
// phase); pulse: sin^2(pi t/duration) up to `duration`, 0 after (a smooth
// pulse: its value and slope vanish at both ends).  A static solve takes the
// full load (g = 1).
struct LoadHistory {
    enum class Kind { held, ramp, removed, harmonic, pulse } kind = Kind::held;
    double duration = 0, at = 0, frequency = 0, phase = 0;  // s, s, Hz, rad
    double factor(double t) const;
    double integral(double t) const;  // the integral of g from 0 to t [s] (a velocity's displacement)
    bool constant() const { return kind == Kind::held; }
};

class DisplacementBC {
public:
    virtual ~DisplacementBC() = default;
    virtual const char* type() const = 0;
    // The time at which the condition is evaluated next (a step's t^{n+1}):
    // a load with a history takes its factor from it.
    virtual void setTime(double) {}
    virtual bool timeDependent() const { return false; }
    // What the pressure equation of the velocity-pressure formulation needs:
    //  - whether the face is loaded by a traction (which may depend on the
    //    face's displacement D_b): the pressure then needs a condition there
    //    (pressure_bc); otherwise the displacement flux through the face is
    //    known from D_b and p needs none;
    //  - that traction, or that flux.
    virtual bool givesTraction() const { return false; }
    virtual Vec2 traction(const FaceGeometry&, const Vec2& Db) const { (void)Db; return Vec2::Zero(); }
    virtual double displacementFlux(const Vec2& Db, const Vec2& S) const { return Db.dot(S); }
    virtual void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke& law, double pb,
                          Vec2& Db, Tensor2& Gb) const = 0;
    virtual void snGrad(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2& Db,
                        const Tensor2& Gb, const Hooke& law, Vec2& internal, Vec2& boundary) const = 0;
    // The condition the velocity meets on this side, for a stress that acts on
    // U (a fluid's viscous stress, hooke_operator.hpp): by default the side's
    // traction is carried by the part that acts on D and by the pressure, and
    // the viscous traction is 0; a side that gives the displacement gives the
    // velocity (its rate), a symmetry plane is one for U too.
    virtual std::unique_ptr<DisplacementBC> rateCondition() const;
};

// A condition that gives the boundary value (a Dirichlet condition per
// component: "fixed", "velocity"): D_b from value(), the boundary gradient
// with the normal derivative (D_b - D_P')/dn, implicit in D_P.
class GivenValueBC : public DisplacementBC {
public:
    virtual Vec2 value(const FaceGeometry& g) const = 0;
    void evaluate(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Hooke&, double, Vec2& Db,
                  Tensor2& Gb) const override;
    void snGrad(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2& Db, const Tensor2& Gb,
                const Hooke& law, Vec2& internal, Vec2& boundary) const override;
};

using VectorOfPoint = std::function<Vec2(const Vec2& x)>;
using TractionOfPoint = std::function<Vec2(const Vec2& x, const Vec2& n)>;
using BodyForce = std::function<Vec2(int cell, double t)>;  // per unit volume, in a cell
// A body force given as a function of the point, taken at the cell centres.
inline BodyForce atCellCentres(const Mesh& m, std::function<Vec2(const Vec2& x, double t)> f) {
    return [&m, f = std::move(f)](int cell, double t) { return f(m.C[cell], t); };
}

std::unique_ptr<DisplacementBC> fixedBC(VectorOfPoint displacement);
std::unique_ptr<DisplacementBC> tractionBC(TractionOfPoint traction, LoadHistory history = {});
std::unique_ptr<DisplacementBC> symmetryBC();
// An elastic support (a Winkler bed): the traction -k (D_b - D0).
std::unique_ptr<DisplacementBC> springBC(double stiffness, Vec2 rest);
// A wall moving in time: the velocity V g(t), so the displacement V G(t), G = integral of g.
std::unique_ptr<DisplacementBC> velocityBC(Vec2 velocity, LoadHistory history);
// No normal derivative (D_b = D_P', the cell's value at the foot of the face
// normal; G_b its tangential gradient): exact for fields that do not vary across the side.
std::unique_ptr<DisplacementBC> zeroGradientBC();

// Boundary gradient whose normal derivative is (Db - D_P')/dn, D_P' being
// D_P moved to the foot of the face normal (the non-orthogonal correction),
// and whose tangential derivatives are the owner cell's.
Tensor2 gradientWithNormalDerivative(const FaceGeometry& g, const Vec2& DP, const Tensor2& GP, const Vec2& Db);

using DisplacementBCs = std::array<std::unique_ptr<DisplacementBC>, 4>;  // by Side
// A load with a history: a coupled step's constants change every step.
inline bool anyTimeDependent(const DisplacementBCs& bcs) {
    for (const auto& bc : bcs)
        if (bc->timeDependent()) return true;
    return false;
}

}  // namespace unifsi
