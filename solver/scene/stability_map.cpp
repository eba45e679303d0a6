#include "scene/stability_map.hpp"
#include "scene/scene.hpp"
#include <cmath>
#include <sstream>

namespace unifsi {

double courantNumber(const Scene& s) {
    if (s.time.steady) return 0.0;
    const MeshSpec& m = s.mesh;
    double h;
    if (m.type == MeshType::annulus) {  // the thinnest radial cell and the inner arc's cell
        const double radial = m.thickness / m.nx * std::min(1.0, m.grading);
        h = std::min(radial, m.innerRadius * (M_PI / 2) / m.ny);
    } else {
        h = std::min(m.length / m.nx, m.height / m.ny);
    }
    return s.time.dt * s.material.dilatationalSpeed() / h;
}

namespace {
std::string num(double x) {
    std::ostringstream o;
    o.precision(2);
    o << x;
    return o.str();
}
}  // namespace

std::vector<std::string> knownGrowth(const Scene& s) {
    std::vector<std::string> w;
    if (s.time.steady || s.formulation != FormulationKind::velocityPressure) return w;
    const double C = courantNumber(s);
    if (!std::isfinite(C)) return w;  // incompressible: its own rules (scene.cpp)
    const bool bdf2 = s.time.scheme == Scheme::bdf2, nm = s.solver.pressureBC == PressureBC::normalMomentum;
    const std::string at = "Courant number " + num(C) + ": ";
    // The fixed PISO loops' splitting error grows where their iteration does
    // not contract (stability map, section 2).
    if (s.solver.strategy == Strategy::segregated && s.solver.piso.tolerance <= 0 && C >= 10)
        w.push_back(at + "the stability map (reports/stability/README.md) measured every fixed PISO loop count "
                         "(1x1, the paper's 2x4, 2x20) growing or diverging at Courant numbers 10 and 100 (worst momentum "
                         "residual 0.38-0.49 at 10); use solver.strategy \"coupled\" or a smaller time.dt");
    // One outer loop a step (the map's PISO 1x1): diverging at Courant numbers
    // 0.1 and 1 and in every sweep at dt = 1e-4 s with normal momentum, and
    // with cell pressure under BDF2 (its boundary flux lags the velocity by
    // the step); traction balance and cell pressure with Euler held there.
    const bool cp = s.solver.pressureBC == PressureBC::cellPressure;
    if (s.solver.strategy == Strategy::segregated && s.solver.piso.outer == 1 && s.solver.piso.tolerance <= 0 && (nm || (cp && bdf2)))
        w.push_back(at + "the stability map (reports/stability/README.md) measured one PISO outer loop a step (1x1) with " +
                    std::string(nm ? "normal momentum" : "cell pressure and BDF2") +
                    " diverging at Courant numbers 0.1 and 1 and across its sweeps at dt = 1e-4 s; use piso.outer >= 2 "
                    "or solver.strategy \"coupled\"");
    // A fluid's pressure side under the segregated loops with traction balance:
    // the plane pulses of reports/fsi/waves.md (fluid Courant number 0.5)
    // carried an odd-even wave of 2 to 7.6 times the pulse on 300 to 2400 cells
    // (the other closures, and the coupled strategy: 0.5-4.4%).
    bool fluidPressureSide = false;
    for (const auto& b : s.boundaries) fluidPressureSide = fluidPressureSide || boundaryType(b.type).medium == SideMedium::fluid;
    if (fluidPressureSide && s.solver.strategy == Strategy::segregated && s.solver.pressureBC == PressureBC::tractionBalance)
        w.push_back("a fluid's pressure side with traction balance under the segregated loops: the plane pulse of "
                    "reports/fsi/waves.md carried a parasitic odd-even wave larger than the pulse itself on every mesh (the "
                    "other closures: under 5%); use pressure_bc \"cell-pressure\" or solver.strategy \"coupled\"");
    // The operator's growing complex pair (section 1; issue 19): a scheme hides
    // it while its damping per step exceeds |Im omega| dt.  Thresholds measured
    // and predicted on the 20x5 beam's 20x5 cells (dx = 1 m, c = 1927 m/s).
    // The cell-pressure closure has no such pair (energy-stable: solver/README.md).
    const double threshold = nm ? (bdf2 ? 0.29 : 0.027) : (bdf2 ? 0.11 : 0.001);
    if (s.solver.pressureBC != PressureBC::cellPressure && C < threshold)
        w.push_back(at + "the velocity-pressure operator has a slowly growing complex pair (" +
                    std::string(nm ? "normal-momentum: 3533 +- 45i" : "traction-balance: 2388 +- 0.73i") +
                    " rad/s on the 20x5 beam's 20x5 cells) that " + (bdf2 ? "BDF2" : "Euler") +
                    "'s damping hides only above Courant number about " + num(threshold) +
                    " there (reports/stability/README.md): a long run may grow; pressure_bc \"cell-pressure\" has no such mode");
    return w;
}

}  // namespace unifsi
