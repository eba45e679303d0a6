// Closed-form references for the cantilever beam and for elastic waves.
// Each formula is one function, with its equation and source.
#pragma once

namespace unifsi::analytic {

// Static end deflection of a cantilever of length L and height h under a
// uniform end shear stress tau (plane stress, 2D elasticity with the shear
// correction): the paper's Eq. 19, after Timoshenko & Goodier,
//   delta = 4 tau L^3 / (E h^2) [1 + 3/4 (1+nu) (h/L)^2].
double cantileverEndDeflection(double tau, double L, double h, double E, double nu);

// The first root of cos(x) cosh(x) = -1 (clamped-free Euler-Bernoulli beam),
// found by GSL's Brent solver: 1.8751040687...
double cantileverRoot();

// Fundamental frequency [Hz] of a clamped-free Euler-Bernoulli beam of a
// rectangular section: the paper's Eq. 20, omega^2 = x1^4 E h^2 / (12 rho L^4).
double eulerBernoulliFrequency(double E, double rho, double L, double h);

// Cowper's (1966) shear coefficient of a rectangular section: 10(1+nu)/(12+11nu).
double cowperShearCoefficient(double nu);

// Fundamental bending frequency [Hz] of a clamped-free Timoshenko beam of a
// rectangular section (shear deformation and rotary inertia), shear
// coefficient kappa, G = E / (2(1+nu)).  The eigenproblem
//   kappa G A (w'' - phi') + rho A omega^2 w = 0
//   E I phi'' + kappa G A (w' - phi) + rho I omega^2 phi = 0
//   w = phi = 0 at x = 0;  phi' = 0, w' - phi = 0 at x = L
// is solved exactly: the transfer matrix exp(M L) of the first-order system
// (Eigen's matrix exponential) and a GSL Brent root of the free-end
// determinant, bracketed below the Euler-Bernoulli frequency.
double timoshenkoFrequency(double E, double nu, double rho, double L, double h, double kappa);

// The section a Timoshenko beam needs (per unit depth): bending stiffness EI,
// shear stiffness kappa G A, mass rho A and rotary inertia rho I per length.
struct BeamSection { double EI, shearStiffness, rhoA, rhoI; };
// The same exact clamped-free Timoshenko frequency [Hz] for any section.
double timoshenkoFrequency(const BeamSection& s, double L);

// Plane strain of a beam is plane stress with E' = E/(1-nu^2), nu' = nu/(1-nu).
struct PlaneMaterial { double E, nu; };
PlaneMaterial planeStrainEquivalent(double E, double nu);

// Wave speeds [m/s]
double barWaveSpeed(double E, double rho);                      // sqrt(E/rho): 1D stress wave
double dilatationalSpeedPlaneStress(double E, double nu, double rho);  // sqrt(E/(rho(1-nu^2)))
double dilatationalSpeedPlaneStrain(double E, double nu, double rho);  // sqrt((lambda+2mu)/rho), 3D lambda
double shearWaveSpeed(double E, double nu, double rho);         // sqrt(mu/rho)

}  // namespace unifsi::analytic
