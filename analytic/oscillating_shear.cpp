#include "oscillating_shear.hpp"
#include <cmath>

namespace unifsi::analytic {

namespace {
struct Coefficients {
    std::complex<double> A, B, C, k, q;
};
Coefficients solve(const OscillatingShear& s) {
    using C = std::complex<double>;
    const C i(0, 1);
    const C k = s.omega * std::sqrt(s.rhoS / s.muS);
    const C q = C(1, 1) / s.penetrationDepth();
    // C = chi A with chi from the shear stress at the interface; B = A sin(k Hs)
    const C chi = s.muS * k * std::cos(k * s.Hs) / (i * s.omega * s.eta * q);
    const C A = s.V / (std::sin(k * s.Hs) * std::cosh(q * s.Hf) + chi * std::sinh(q * s.Hf));
    return {A, A * std::sin(k * s.Hs), chi * A, k, q};
}
}  // namespace

double OscillatingShear::penetrationDepth() const { return std::sqrt(2 * eta / (rhoF * omega)); }

OscillatingShear::C OscillatingShear::amplitude(double y) const {
    const Coefficients c = solve(*this);
    if (y <= Hs) return c.A * std::sin(c.k * y);
    return c.B * std::cosh(c.q * (y - Hs)) + c.C * std::sinh(c.q * (y - Hs));
}

double OscillatingShear::shearStress(double y, double t) const {
    const Coefficients c = solve(*this);
    const C i(0, 1);
    // solid: mu_s dD/dy = mu_s U'/(i omega); fluid: eta U'
    const C tau = y <= Hs ? muS * c.A * c.k * std::cos(c.k * y) / (i * omega)
                          : eta * c.q * (c.B * std::sinh(c.q * (y - Hs)) + c.C * std::cosh(c.q * (y - Hs)));
    return std::imag(tau * std::exp(C(0, omega * t)));
}

}  // namespace unifsi::analytic
