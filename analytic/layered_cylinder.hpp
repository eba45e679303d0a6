// A thick-walled cylinder of several concentric layers (a compound tube)
// under internal and external pressure, plane strain or plane stress.  In
// each layer u_r = A r + B/r (Lame), so with the in-plane lambda
//   sigma_rr = 2(lambda+mu) A - 2 mu B/r^2,   sigma_tt = 2(lambda+mu) A + 2 mu B/r^2,
//   sigma_zz = 2 lambda A (plane strain) or 0 (plane stress),
// and the solid pressure p = -(sigma_rr + sigma_tt + sigma_zz)/3 is constant in
// each layer: it jumps at every interface, as does sigma_tt.  The 2n constants
// follow from sigma_rr = -p_in at the inner radius, -p_out at the outer one,
// and u_r and sigma_rr continuous at each interface (a 2n x 2n solve).
#pragma once
#include <vector>

namespace unifsi::analytic {

struct CylinderLayer { double E, nu, outerRadius; };

class LayeredCylinder {
public:
    // layers from the inside out; planeStrain false: plane stress.
    LayeredCylinder(double innerRadius, std::vector<CylinderLayer> layers, bool planeStrain, double pIn, double pOut = 0);
    int layerAt(double r) const;  // the layer holding r (an interface belongs to the outer layer)
    double radialDisplacement(double r) const;
    double sigmaRR(double r) const;
    double sigmaTT(double r) const;
    double sigmaZZ(double r) const;
    double solidPressure(double r) const;

private:
    double a_;
    std::vector<CylinderLayer> layers_;
    bool planeStrain_;
    std::vector<double> A_, B_, mu_, lambda_;  // per layer (lambda: the in-plane one)
};

}  // namespace unifsi::analytic
