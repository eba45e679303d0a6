#include "resources.hpp"
#include "scene.hpp"
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace unifsi {

// The model, fitted to the peak resident memory (/usr/bin/time, maxrss) of
// the 20x5 beam's runs on meshes 80x20 to 1600x20 and 100x100 to 200x200,
// both formulations, static, Euler and BDF2 (README, "Memory"):
//  - segregated: 1.1-2.2 (displacement) and 1.7-2.8 (velocity-pressure) kB per
//    cell besides the program's 6 MB: fields, matrices, factors of one unknown
//    per cell;
//  - coupled: the probed step matrices and their LU.  Per cell 9-16 kB
//    (displacement, static or Euler), 15-29 (BDF2: a second system for its
//    start-up step), 22-61 and 34-109 (velocity-pressure), growing with the
//    short side of the mesh m (the factor's fill): a * max(1, (m/20)^0.25).
//    Above kKrylovCells cells (solver.factorisation "auto") or with "krylov",
//    no factor and no history matrices: J, L and the multigrid, measured
//    (VmHWM) 2.55-2.6 kB per cell (displacement, Euler, 640x160 and 1280x320;
//    static 2.2, BDF2 3.8 on 640x160) and 3.4-3.5 (velocity-pressure, Euler;
//    BDF2 5.2); the model takes 3 (BDF2 4.5) and 4 (BDF2 6).
// Both times 1.2: the estimate is 1.04 to 3 times every measured peak (the
// Krylov solve's 1.37 to 1.67 times).
double estimateMemoryBytes(const Scene& s, Strategy strategy, bool withRecords) {
    const double kB = 1024.0, N = double(s.mesh.nx) * s.mesh.ny, m = std::min(s.mesh.nx, s.mesh.ny);
    const bool vp = s.formulation == FormulationKind::velocityPressure;
    const bool bdf2 = !s.time.steady && s.time.scheme == Scheme::bdf2;
    double perCell;
    if (strategy == Strategy::segregated) {
        perCell = (vp ? 2.7 : 2.0) * kB;
    } else if (s.coupledSolve.iterative()) {
        perCell = (vp ? (bdf2 ? 6 : 4) : (bdf2 ? 4.5 : 3)) * kB;
    } else {
        const double a = vp ? (bdf2 ? 53 : 36) : (bdf2 ? 19 : 13);
        perCell = a * kB * std::max(1.0, std::pow(m / 20.0, 0.25));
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

double physicalMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? double(pages) * double(size) : 4.0 * 1073741824.0;
}

double defaultMemoryLimitBytes() { return 0.5 * physicalMemoryBytes(); }

double residentBytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmRSS:", 0) == 0) return 1024.0 * std::stod(line.substr(6));  // kB
    return peakResidentBytes();
}

double peakResidentBytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::stod(line.substr(6));  // kB
    struct rusage ru;
    if (::getrusage(RUSAGE_SELF, &ru) != 0) return std::nan("");
#ifdef __APPLE__
    return double(ru.ru_maxrss);  // bytes on macOS
#else
    return 1024.0 * double(ru.ru_maxrss);
#endif
}

}  // namespace unifsi
