#include "scene/references.hpp"
#include "beam.hpp"
#include "lame.hpp"
#include "plane_wave.hpp"
#include <algorithm>
#include <cmath>

namespace unifsi {

namespace an = analytic;

namespace {

bool isType(const Scene& s, Side side, const char* type) { return s.boundaries[static_cast<int>(side)].type == type; }
bool isFree(const Scene& s, Side side) {
    const BoundarySpec& x = s.boundaries[static_cast<int>(side)];
    return x.type == "traction" && x.traction.norm() == 0 && x.pressure == 0;
}

// A cantilever clamped on the left, loaded by a uniform shear traction on the
// right, free above and below; the probe on the loaded end.
void cantilever(const Scene& s, const ProbeSpec& p, const std::string& c, std::vector<Reference>& out) {
    const auto& b = s.boundaries;
    if (!(s.regions.empty() && s.mesh.type == MeshType::rectangle && s.mesh.geometry == Geometry::planar && isType(s, Side::left, "fixed") &&
          b[0].displacement.norm() == 0 && isType(s, Side::right, "traction") && isFree(s, Side::bottom) &&
          isFree(s, Side::top) && b[1].traction.x() == 0 && b[1].pressure == 0 && c == "y" &&
          std::abs(p.point.x() - (s.mesh.origin.x() + s.mesh.length)) < 1e-9 * s.mesh.length))
        return;
    const double E = s.material.E, nu = s.material.nu;
    const an::PlaneMaterial m = s.material.plane == Plane::strain ? an::planeStrainEquivalent(E, nu) : an::PlaneMaterial{E, nu};
    const double d = an::cantileverEndDeflection(b[1].traction.y(), s.mesh.length, s.mesh.height, m.E, m.nu);
    const bool held = b[1].history.constant();
    out.push_back({d, "static deflection δ (Eq. 19)", s.time.steady && held ? Reference::Of::final : Reference::Of::none});
    // 2δ is the first peak of a load applied at once to a beam at rest, and
    // of nothing else (a ramp, a released beam, a harmonic load).
    if (!s.time.steady && s.initial.atRest() && held)
        out.push_back({2 * d, "2δ: the peak of a load applied at once", Reference::Of::peak});
}

// A thick cylinder in plane strain under an inner pressure: the annulus's
// inner side loaded, its outer side free, symmetry on the two radial cuts.
void lame(const Scene& s, const ProbeSpec& p, const std::string& c, std::vector<Reference>& out) {
    const auto& b = s.boundaries;
    if (!(s.regions.empty() && s.mesh.type == MeshType::annulus && s.material.plane == Plane::strain && isType(s, Side::left, "traction") &&
          b[0].traction.norm() == 0 && b[0].history.constant() && isFree(s, Side::right) && isType(s, Side::bottom, "symmetry") &&
          isType(s, Side::top, "symmetry")))
        return;
    const an::LameCylinder l(s.mesh.innerRadius, s.mesh.thickness, b[0].pressure, s.material.E, s.material.nu);
    const double r = p.point.norm(), th = std::atan2(p.point.y(), p.point.x());
    const double v = c == "Dr" ? l.radialDisplacement(r) : c == "x" ? l.radialDisplacement(r) * std::cos(th)
                     : c == "y" ? l.radialDisplacement(r) * std::sin(th) : c == "srr" ? l.sigmaRR(r)
                     : c == "stt" ? l.sigmaTT(r) : c == "szz" ? l.sigmaZZ(r) : c == "p" ? l.solidPressure(r)
                     : c == "srt" || c == "Dt" ? 0.0 : std::nan("");
    if (!std::isfinite(v)) return;
    // A transient run swings about the static answer: drawn, not compared.
    out.push_back({v, s.time.steady ? "Lamé (Eq. 17)" : "Lamé, static (Eq. 17)",
                   s.time.steady ? Reference::Of::final : Reference::Of::none});
}

// A pressure pulse p_i at x = 0 into an inviscid fluid over [0, a], a solid
// beyond, slip walls above and below (plane strain, a wave in uniaxial
// strain).  A probe's peak is the incident pulse's (fluid: p_i) or the
// transmitted one's (solid: sigma_xx = -T p_i, p = T p_i K_s/(lambda + 2 mu))
// when the pulse has passed the probe whole before the run ends and before
// the first reflection arrives there.
void planeWave(const Scene& s, const ProbeSpec& p, const std::string& c, std::vector<Reference>& out) {
    const auto& b = s.boundaries;
    if (!(s.formulation == FormulationKind::velocityPressure && s.mesh.type == MeshType::rectangle &&
          s.mesh.geometry == Geometry::planar && s.mesh.skew == 0 && s.material.plane == Plane::strain && s.regions.size() == 1 &&
          s.regions[0].isFluid && s.regions[0].cells == RegionSpec::Cells::box && s.regions[0].fluid.viscosity == 0 &&
          s.regions[0].fluid.convection == Convection::none && std::isfinite(s.regions[0].fluid.bulkModulus) &&
          isType(s, Side::left, "pressure") && b[0].history.kind == LoadHistory::Kind::pulse &&
          isType(s, Side::bottom, "symmetry") && isType(s, Side::top, "symmetry") && !s.time.steady && s.initial.atRest()))
        return;
    const RegionSpec& w = s.regions[0];
    const double x0 = s.mesh.origin.x(), y0 = s.mesh.origin.y(), xR = x0 + s.mesh.length, tol = 1e-9 * s.mesh.length;
    // The fluid fills the left part of the strip, the whole height.
    if (!(w.lo.x() <= x0 + tol && w.hi.x() > x0 && w.hi.x() < xR && w.lo.y() <= y0 + tol &&
          w.hi.y() >= y0 + s.mesh.height - tol))
        return;
    const an::PlaneWaveInterface pw{w.fluid.rho, w.fluid.bulkModulus, s.material.E, s.material.nu, s.material.rho};
    const double a = w.hi.x() - x0, x = p.point.x() - x0, tau = b[0].history.duration, pi = b[0].pressure;
    const double cf = pw.fluidSpeed(), cs = pw.solidSpeed(), end = s.time.end;
    if (x > 0 && x < a) {
        // Incident from x/cf to x/cf + tau; the interface's reflection from (2a - x)/cf.
        if (c == "p" && x / cf + tau <= std::min(end, (2 * a - x) / cf))
            out.push_back({pi, "incident pulse p_i", Reference::Of::peak});
    } else if (x > a && x < s.mesh.length) {
        // Transmitted from a/cf + (x - a)/cs; reflected at the right end from a/cf + (2 L - a - x)/cs.
        const double arrive = a / cf + (x - a) / cs, back = a / cf + (2 * s.mesh.length - a - x) / cs;
        if (arrive + tau <= std::min(end, back)) {
            if (c == "sxx") out.push_back({-pw.transmission() * pi, "transmitted -T p_i", Reference::Of::peak});
            if (c == "p") out.push_back({pw.transmission() * pw.pressureJump() * pi, "transmitted T p_i K_s/(λ+2μ)", Reference::Of::peak});
        }
    }
}

}  // namespace

std::vector<Reference> references(const Scene& s, const ProbeSpec& p, const std::string& c) {
    std::vector<Reference> out;
    cantilever(s, p, c, out);
    lame(s, p, c, out);
    planeWave(s, p, c, out);
    return out;
}

double comparedValue(const Reference& r, const std::vector<double>& v) {
    if (v.empty() || r.of == Reference::Of::none) return std::nan("");
    if (r.of == Reference::Of::final) return v.back();
    return r.value >= 0 ? *std::max_element(v.begin(), v.end()) : *std::min_element(v.begin(), v.end());
}

}  // namespace unifsi
