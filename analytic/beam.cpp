#include "beam.hpp"
#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <stdexcept>

namespace unifsi::analytic {

namespace {
// Brent's method on [a, b] (f(a) f(b) < 0), to a relative tolerance.
template <class F>
double brent(F f, double a, double b, double rel = 1e-14) {
    gsl_function gf;
    gf.function = [](double x, void* p) { return (*static_cast<F*>(p))(x); };
    gf.params = &f;
    gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(s, &gf, a, b);
    double x = 0.5 * (a + b);
    for (int it = 0; it < 200; ++it) {
        gsl_root_fsolver_iterate(s);
        x = gsl_root_fsolver_root(s);
        if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, rel) == GSL_SUCCESS)
            break;
    }
    gsl_root_fsolver_free(s);
    return x;
}
}  // namespace

double cantileverEndDeflection(double tau, double L, double h, double E, double nu) {
    return 4.0 * tau * L * L * L / (E * h * h) * (1.0 + 0.75 * (1.0 + nu) * (h / L) * (h / L));
}

double cantileverRoot() {
    return brent([](double x) { return std::cos(x) * std::cosh(x) + 1.0; }, 1.5, 2.5);
}

double eulerBernoulliFrequency(double E, double rho, double L, double h) {
    double x1 = cantileverRoot();
    double omega2 = std::pow(x1, 4) * E * h * h / (12.0 * rho * std::pow(L, 4));
    return std::sqrt(omega2) / (2.0 * M_PI);
}

double cowperShearCoefficient(double nu) { return 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu); }

double timoshenkoFrequency(double E, double nu, double rho, double L, double h, double kappa) {
    const double G = E / (2.0 * (1.0 + nu));
    return timoshenkoFrequency(BeamSection{E * h * h * h / 12.0, kappa * G * h, rho * h, rho * h * h * h / 12.0}, L);
}

double timoshenkoFrequency(const BeamSection& s, double L) {
    const double a = s.shearStiffness / s.EI;
    // Free-end determinant for the state y = (w, w', phi, phi') started from
    // the clamped end with w'(0) and phi'(0) free.
    auto det = [&](double omega) {
        double w2 = omega * omega;
        Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
        M(0, 1) = 1.0;
        M(1, 0) = -s.rhoA * w2 / s.shearStiffness;
        M(1, 3) = 1.0;
        M(2, 3) = 1.0;
        M(3, 1) = -a;
        M(3, 2) = a - s.rhoI * w2 / s.EI;
        Eigen::Matrix4d T = (M * L).exp();
        return T(3, 1) * (T(1, 3) - T(2, 3)) - T(3, 3) * (T(1, 1) - T(2, 1));
    };
    const double x1 = cantileverRoot();
    const double wEB = x1 * x1 * std::sqrt(s.EI / (s.rhoA * std::pow(L, 4)));
    // Shear and rotary inertia only lower the frequency: scan up to omega_EB.
    double lo = 0.05 * wEB, dlo = det(lo);
    for (double hi = lo + 0.005 * wEB; hi <= 1.02 * wEB; hi += 0.005 * wEB) {
        double dhi = det(hi);
        if ((dlo < 0) != (dhi < 0)) return brent(det, lo, hi) / (2.0 * M_PI);
        lo = hi;
        dlo = dhi;
    }
    throw std::runtime_error("timoshenkoFrequency: no root below the Euler-Bernoulli frequency");
}

PlaneMaterial planeStrainEquivalent(double E, double nu) { return {E / (1.0 - nu * nu), nu / (1.0 - nu)}; }

double barWaveSpeed(double E, double rho) { return std::sqrt(E / rho); }
double dilatationalSpeedPlaneStress(double E, double nu, double rho) { return std::sqrt(E / (rho * (1.0 - nu * nu))); }
double dilatationalSpeedPlaneStrain(double E, double nu, double rho) {
    return std::sqrt(E * (1.0 - nu) / (rho * (1.0 + nu) * (1.0 - 2.0 * nu)));
}
double shearWaveSpeed(double E, double nu, double rho) { return std::sqrt(E / (2.0 * (1.0 + nu) * rho)); }

}  // namespace unifsi::analytic
