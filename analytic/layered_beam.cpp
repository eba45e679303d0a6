#include "layered_beam.hpp"
#include <cmath>
#include <stdexcept>

namespace unifsi::analytic {

double neutralAxis(const std::vector<Layer>& layers) {
    double EA = 0, EAy = 0, y = 0;
    for (const Layer& l : layers) {
        EA += l.E * l.thickness;
        EAy += l.E * l.thickness * (y + 0.5 * l.thickness);
        y += l.thickness;
    }
    return EAy / EA;
}

BeamSection layeredSection(const std::vector<Layer>& layers) {
    if (layers.empty()) throw std::invalid_argument("layeredSection: no layer");
    const double y0 = neutralAxis(layers);
    BeamSection s{0, 0, 0, 0};
    double y = 0;
    for (const Layer& l : layers) {
        const double c = y + 0.5 * l.thickness - y0, h = l.thickness;
        s.EI += l.E * (h * h * h / 12.0 + h * c * c);
        s.rhoA += l.rho * h;
        s.rhoI += l.rho * (h * h * h / 12.0 + h * c * c);
        y += h;
    }
    // int Q^2/G dy, layer by layer from the top (Q(top) = 0); Q is quadratic
    // in each layer, Q^2 quartic: 3-point Gauss-Legendre is exact.
    const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, wg[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    double top = y, Qtop = 0, compliance = 0;
    for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
        const Layer& l = *it;
        const double G = l.E / (2.0 * (1.0 + l.nu)), bottom = top - l.thickness;
        // Q(y) = Qtop + E int_y^top (y' - y0) dy' = Qtop + E/2 ((top-y0)^2 - (y-y0)^2)
        auto Q = [&](double yy) { return Qtop + 0.5 * l.E * ((top - y0) * (top - y0) - (yy - y0) * (yy - y0)); };
        for (int k = 0; k < 3; ++k) {
            const double yy = 0.5 * (top + bottom) + 0.5 * l.thickness * g[k];
            compliance += 0.5 * l.thickness * wg[k] * Q(yy) * Q(yy) / G;
        }
        Qtop = Q(bottom);
        top = bottom;
    }
    s.shearStiffness = s.EI * s.EI / compliance;
    return s;
}

double layeredCantileverDeflection(double F, double L, const std::vector<Layer>& layers) {
    const BeamSection s = layeredSection(layers);
    return F * L * L * L / (3.0 * s.EI) + F * L / s.shearStiffness;
}

}  // namespace unifsi::analytic
