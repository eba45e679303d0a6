#include "scene/resources.hpp"
#include "scene/scene.hpp"
#include <algorithm>
#include <cmath>
#include <string>

namespace unifsi {

// The model, fitted to the peak resident memory of the 20x5 beam's runs
// (README, "Memory"; reports/bench/factor.md), kB per cell besides the
// program's 8 MB:
//  - segregated: 1.1-2.2 (displacement) and 1.7-2.8 (velocity-pressure):
//    fields, matrices, factors of one unknown per cell (/usr/bin/time, maxrss,
//    80x20 to 1600x20 and 100x100 to 200x200);
//  - coupled, a factor: the probed step matrices and their factor.  The band
//    LU on small meshes (the short side m <= 20: 8 kB, velocity-pressure 20,
//    BDF2 23, measured on 80x20); UMFPACK above, whose nested-dissection fill
//    grows like log m per cell: measured (VmHWM, static and Euler) 7.2-8.2 kB
//    on 160x40, 7.3-7.8 on 320x80, 8.1-8.8 on 640x160, 9.2 on 1280x320
//    (static), BDF2 (two systems) 10.6, 11.9 and 14.1; velocity-pressure
//    15.4-16.8, 17.4-17.6 and 19.7-20.8, BDF2 25.9, 30.3 and 35.2.  The model
//    a (1 + 0.15 log2(m / 40)), a = 8.2 (BDF2 12) and 17 (BDF2 27);
//  - coupled, the Krylov solve (solver.factorisation "krylov", or "auto" when
//    no factor fits): J, L and the multigrid, measured 2.55-2.6 kB per cell
//    (displacement, Euler, 640x160 and 1280x320; static 2.2, BDF2 3.8 on
//    640x160) and 3.4-3.5 (velocity-pressure, Euler; BDF2 5.2); the model
//    takes 3 (BDF2 4.5) and 4 (BDF2 6).
// All times 1.2: the estimate is 1.0 to 1.5 times every measured peak but
// velocity-pressure BDF2 on 640x160's (0.99 before the factor 1.2).
double estimateMemoryBytes(const Scene& s, Strategy strategy, bool withRecords, bool krylov) {
    const double kB = 1024.0, N = double(s.mesh.nx) * s.mesh.ny, m = std::min(s.mesh.nx, s.mesh.ny);
    const bool vp = s.formulation == FormulationKind::velocityPressure;
    const bool bdf2 = !s.time.steady && s.time.scheme == Scheme::bdf2;
    double perCell;
    if (strategy == Strategy::segregated) {
        perCell = (vp ? 2.7 : 2.0) * kB;
    } else if (krylov || s.solver.coupledSolve.iterative()) {
        perCell = (vp ? (bdf2 ? 6 : 4) : (bdf2 ? 4.5 : 3)) * kB;
    } else if (m <= 20) {
        perCell = (vp ? (bdf2 ? 23 : 20) : (bdf2 ? 12 : 8)) * kB;
    } else {
        const double a = vp ? (bdf2 ? 27 : 17) : (bdf2 ? 12 : 8.2);
        perCell = a * kB * (1 + 0.15 * std::log2(std::max(1.0, m / 40.0)));
    }
    double bytes = 8.0 * 1048576 + 1.2 * N * perCell;
    // solver.propagate: the step map's dense power, its square and a copy
    // (the history: about 8 values a cell, 12 for velocity-pressure).
    if (strategy == Strategy::coupled && s.propagate) {
        const double history = (vp ? 12.0 : 8.0) * N;
        bytes += 3 * history * history * 8;
    }
    // The final fields as text; the recorded probe series (t and two
    // components a probe), and their copies in the summary's analysis.
    bytes += 200 * N;
    const double records = s.time.steady ? 1 : double(s.time.steps) / s.probeEvery + 2;
    if (withRecords) bytes += 2 * records * (8 + 16.0 * s.probes.size());
    return bytes;
}

}  // namespace unifsi
