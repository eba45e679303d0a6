#include "time_schemes.hpp"
#include <Eigen/Eigenvalues>
#include <cmath>

namespace unifsi::analytic {

// Time in units of dt (dt = 1, omega = w): the coefficients of d/dt at t^{n+1}
// are c0 x^{n+1} + c1 x^n + c2 x^{n-1}: Euler (1, -1, 0), BDF2 (3/2, -2, 1/2).
Eigen::MatrixXd amplificationMatrix(SchemeKind s, double w) {
    const double w2 = w * w;
    const bool bdf2 = s == SchemeKind::displacementBDF2 || s == SchemeKind::velocityPressureBDF2;
    const double c0 = bdf2 ? 1.5 : 1.0, c1 = bdf2 ? -2.0 : -1.0, c2 = bdf2 ? 0.5 : 0.0;
    Eigen::MatrixXd G;
    switch (s) {
    case SchemeKind::displacementEuler:
    case SchemeKind::displacementBDF2: {
        // state (D^n, D^{n-1}, V^n, V^{n-1}); V^{n+1} = c0 D^{n+1} + c1 D^n + c2 D^{n-1},
        // c0 V^{n+1} + c1 V^n + c2 V^{n-1} = -w^2 D^{n+1}
        G = Eigen::MatrixXd::Zero(4, 4);
        const double den = c0 * c0 + w2;
        Eigen::RowVector4d D1(-c0 * c1 / den, -c0 * c2 / den, -c1 / den, -c2 / den);
        G.row(0) = D1;
        G(1, 0) = 1.0;
        G.row(2) = c0 * D1;
        G(2, 0) += c1;
        G(2, 1) += c2;
        G(3, 2) = 1.0;
        break;
    }
    case SchemeKind::velocityPressureEuler:
    case SchemeKind::velocityPressureBDF2: {
        // state (D^n, U^n, U^{n-1}); D^{n+1} = D^n + (U^{n+1} + U^n)/2,
        // c0 U^{n+1} + c1 U^n + c2 U^{n-1} = -w^2 D^{n+1}
        // => (c0 + w^2/2) U^{n+1} = -w^2 D^n - (c1 + w^2/2) U^n - c2 U^{n-1}
        G = Eigen::MatrixXd::Zero(3, 3);
        const double den = c0 + 0.5 * w2;
        Eigen::RowVector3d U1(-w2 / den, -(c1 + 0.5 * w2) / den, -c2 / den);
        G.row(1) = U1;
        G.row(0) = 0.5 * U1;
        G(0, 0) += 1.0;
        G(0, 1) += 0.5;
        G(2, 1) = 1.0;
        break;
    }
    }
    return G;
}

std::complex<double> principalRoot(SchemeKind s, double w) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(amplificationMatrix(s, w));
    std::complex<double> best = 0;
    double bestDist = 1e300;
    for (int i = 0; i < es.eigenvalues().size(); ++i) {
        std::complex<double> l = es.eigenvalues()[i];
        if (l.imag() <= 0) continue;
        double d = std::abs(std::arg(l) - w);
        if (d < bestDist) { bestDist = d; best = l; }
    }
    return best;
}

SchemeProperties schemeProperties(SchemeKind s, double w) {
    std::complex<double> l = principalRoot(s, w);
    double a = std::log(std::abs(l)), b = std::arg(l);
    double zeta = -a / std::sqrt(a * a + b * b);
    return {zeta, w / b - 1.0, std::abs(l)};
}

double amplitudeLoss(SchemeKind s, double omega, double dt, double T) {
    return 1.0 - std::pow(schemeProperties(s, omega * dt).amplitudePerStep, T / dt);
}

double stepResponsePeakLoss(SchemeKind s, double omega, double dt, double T) {
    return 0.5 * amplitudeLoss(s, omega, dt, T);
}

}  // namespace unifsi::analytic
