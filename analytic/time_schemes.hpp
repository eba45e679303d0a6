// Time-scheme theory: the amplification matrix of each scheme the solver
// offers, applied exactly as the solver discretises it to the undamped
// oscillator x'' = -omega^2 x, and what follows from it -- numerical damping
// ratio, relative period error, and the loss in the envelope of a step
// response over a time T.
//   displacement formulation: d2D/dt2 as the scheme's derivative applied twice
//     (Euler, BDF2; solver/core/time_scheme.hpp);
//   velocity-pressure formulation: dU/dt by the scheme, D by the trapezoidal
//     rule of Eq. 8, D^{n+1} = D^n + dt/2 (U^{n+1} + U^n).
// BDF2 is taken in its steady regime (the one-step start-up does not change the
// amplification of the later steps).
#pragma once
#include <Eigen/Core>
#include <complex>

namespace unifsi::analytic {

enum class SchemeKind { displacementEuler, displacementBDF2, velocityPressureEuler, velocityPressureBDF2 };

// state^{n+1} = G state^n for omega*dt = w (states: see time_schemes.cpp).
Eigen::MatrixXd amplificationMatrix(SchemeKind s, double w);
// The eigenvalue of G that carries the physical oscillation (arg close to w).
std::complex<double> principalRoot(SchemeKind s, double w);

struct SchemeProperties {
    double dampingRatio;  // zeta of lambda = exp((-zeta + i sqrt(1-zeta^2)) omega_h dt)
    double periodError;   // T_numerical / T - 1
    double amplitudePerStep;  // |lambda|
};
SchemeProperties schemeProperties(SchemeKind s, double w);

// Loss (fraction) of the oscillation amplitude after time T, and of the peak
// of a step response x = m (1 - cos) whose amplitude equals its mean: half of it.
double amplitudeLoss(SchemeKind s, double omega, double dt, double T);
double stepResponsePeakLoss(SchemeKind s, double omega, double dt, double T);

}  // namespace unifsi::analytic
