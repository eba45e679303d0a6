// The Lame thick-walled cylinder (the paper's Eq. 17 and its Figure 2): inner
// radius a, outer radius b = a + h, internal pressure p (the gas pressure
// p_fi), free outside, plane strain (long tube):
//   sigma_rr = A - B/r^2,  sigma_tt = A + B/r^2,  sigma_rt = 0,
//   A = p a^2/(b^2 - a^2),  B = p a^2 b^2/(b^2 - a^2),
//   sigma_zz = nu (sigma_rr + sigma_tt) = 2 nu A,
//   u_r = (1 + nu)/E ((1 - 2 nu) A r + B/r),
// and the solid pressure p_s = -(sigma_rr + sigma_tt + sigma_zz)/3 = -2(1+nu)A/3,
// uniform through the wall.  At the interface the solid pressure is not the
// gas pressure: p_s/p_fi = -(2/3)(1+nu) a^2/(b^2 - a^2), which grows without
// bound as the wall thins (h/a -> 0).
#pragma once

namespace unifsi::analytic {

struct LameCylinder {
    double a, b, p, E, nu;  // radii, internal pressure, material (plane strain)
    LameCylinder(double innerRadius, double thickness, double pressure, double E, double nu);
    double A() const;
    double B() const;
    double sigmaRR(double r) const;
    double sigmaTT(double r) const;
    double sigmaZZ(double r) const;
    double radialDisplacement(double r) const;
    double solidPressure(double r) const;  // -(srr + stt + szz)/3
};

// The thick-walled sphere under internal pressure p (inner radius a, outer
// b = a + h, free outside; Timoshenko & Goodier, Theory of Elasticity, the
// spherical vessel): with k = p a^3/(b^3 - a^3), at the radius R,
//   sigma_RR = k (1 - b^3/R^3),  sigma_tt = sigma_pp = k (1 + b^3/(2 R^3)),
//   u_R = (k/E) ((1 - 2nu) R + (1 + nu) b^3/(2 R^2)),
// so sigma_tt(a) = p (b^3 + 2a^3)/(2(b^3 - a^3)) at the inner face.
struct LameSphere {
    double a, b, p, E, nu;
    LameSphere(double innerRadius, double thickness, double pressure, double E, double nu);
    double k() const;
    double sigmaRR(double R) const;
    double sigmaTT(double R) const;  // both tangential stresses (meridional and hoop)
    double radialDisplacement(double R) const;
    double pressure(double R) const;  // -(sigma_RR + 2 sigma_tt)/3 = -k: uniform
};

// The interface ratios as functions of h/a and nu alone.
double interfacePressureRatio(double hOverA, double nu);  // p_s(a) / p_fi
double interfaceHoopRatio(double hOverA);                 // sigma_tt(a) / p_fi

}  // namespace unifsi::analytic
