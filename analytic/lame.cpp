#include "lame.hpp"

namespace unifsi::analytic {

LameCylinder::LameCylinder(double innerRadius, double thickness, double pressure, double E_, double nu_)
    : a(innerRadius), b(innerRadius + thickness), p(pressure), E(E_), nu(nu_) {}

double LameCylinder::A() const { return p * a * a / (b * b - a * a); }
double LameCylinder::B() const { return p * a * a * b * b / (b * b - a * a); }
double LameCylinder::sigmaRR(double r) const { return A() - B() / (r * r); }
double LameCylinder::sigmaTT(double r) const { return A() + B() / (r * r); }
double LameCylinder::sigmaZZ(double) const { return 2 * nu * A(); }
double LameCylinder::radialDisplacement(double r) const {
    return (1 + nu) / E * ((1 - 2 * nu) * A() * r + B() / r);
}
double LameCylinder::solidPressure(double r) const { return -(sigmaRR(r) + sigmaTT(r) + sigmaZZ(r)) / 3; }

LameSphere::LameSphere(double innerRadius, double thickness, double pressure, double E_, double nu_)
    : a(innerRadius), b(innerRadius + thickness), p(pressure), E(E_), nu(nu_) {}
double LameSphere::k() const { return p * a * a * a / (b * b * b - a * a * a); }
double LameSphere::sigmaRR(double R) const { return k() * (1 - b * b * b / (R * R * R)); }
double LameSphere::sigmaTT(double R) const { return k() * (1 + b * b * b / (2 * R * R * R)); }
double LameSphere::radialDisplacement(double R) const {
    return k() / E * ((1 - 2 * nu) * R + (1 + nu) * b * b * b / (2 * R * R));
}
double LameSphere::pressure(double) const { return -k(); }

double interfacePressureRatio(double x, double nu) {
    const double k = (1 + x) * (1 + x);  // (b/a)^2
    return -2.0 / 3.0 * (1 + nu) / (k - 1);
}

double interfaceHoopRatio(double x) {
    const double k = (1 + x) * (1 + x);
    return (k + 1) / (k - 1);
}

}  // namespace unifsi::analytic
