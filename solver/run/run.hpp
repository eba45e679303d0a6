// Running a scene: build the mesh, the formulation and its boundary
// conditions from the scene, march in time (or solve the static problem),
// record the probes, and write summary.json, probes.csv and fields.csv.
#pragma once
#include "core/formulation.hpp"
#include "io/output.hpp"
#include "scene/scene.hpp"
#include "run/model.hpp"
#include "run/probes.hpp"
#include "run/splitting_check.hpp"
#include <cmath>
#include <complex>
#include <memory>

namespace unifsi {

struct RunResult {
    std::vector<double> t;
    std::vector<ProbeSeries> probes;
    long steps = 0;
    double wallSeconds = 0;
    double firstStepsSeconds = 0;  // wall time of the first two steps (setup included)
    long laterStepAllocations = 0; // heap allocations inside advance() after the first two steps
    bool propagated = false;       // steps taken at once by advanceMany (not counted above)
    double meanOuter = 0;
    int maxOuter = 0;
    std::string coupledSolve;        // the coupled strategy's solve ("sparse LU (COLAMD)", ...); empty: none
    double krylovIterations = 0;     // per solve, when that solve is iterative
    long unconvergedSteps = 0;
    double worstResidual = 0;
    long firstUnconvergedStep = -1;    // 0: the static solve
    double worstUnconvergedResidual = 0;
    std::string fieldsCsv;  // final cell fields
    long frames = 0;        // VTK frames written (fields/*.vts)
    double fundamentalFrequency = std::nan("");
    std::string divergence;  // why the run stopped early (empty: it ran to the end)
    bool solverFailed = false;  // it stopped because a solve failed (not a divergence of the scheme: no result)  // output.fundamental_frequency [Hz]
    // velocity-pressure only: max |p + K tr(grad D)| over the cells at the end,
    // and that over max |p|: how far the solved pressure is from the
    // constitutive one (NaN for the displacement formulation, where p is derived)
    double pressureDrift = std::nan(""), pressureDriftRelative = std::nan("");
    // solver.strategy "partitioned": its interface operator (partitioned_step.hpp)
    // on the last step's system, and the first step's measured factor per iteration
    struct Partitioned {
        bool on = false;
        int interfaceUnknowns = 0;
        std::complex<double> dominant;
        bool complete = false;
        double relaxationLimit = 0, predictedFactor = std::nan(""), measuredFactor = std::nan("");
        std::string description;  // InterfaceSpectrum::describe
    } partitioned;
    SplittingCheck splitting;           // the segregated loops' (splitting_check.hpp)
    std::vector<std::string> warnings;  // found by the run (the scene's are Scene::warnings)
};

// progress: print step, time, % and time left on stderr (when it is a terminal).
// A run that diverges stops there: its result holds what was recorded until
// then and the reason in `divergence`.  With a directory, the VTK frames
// (output.fields_every; the final one always) are written into it as the run
// goes: fields/step_NNNNNNNNNN.vts and fields.pvd, each whole.
RunResult runScene(const Scene& scene, bool progress, const ResultDir* dir = nullptr);
nlohmann::json summaryOf(const Scene& scene, const RunResult& r);
// Writes probes.csv, fields.csv and summary.json (last) into a directory
// opened for this run (output.hpp: locked, the previous result set removed).
void writeResults(const ResultDir& dir, const Scene& scene, const RunResult& r);

// What a user must be told about a finished run (one function, so that the
// program and the study drivers judge a run alike).
struct Verdict {
    bool failed = false;             // diverged, or unconverged without solver.allow_unconverged
    bool unconvergedRefused = false; // unconverged without solver.allow_unconverged
    std::vector<std::string> lines;  // the messages, each a sentence for stderr
};
Verdict verdictOf(const Scene& scene, const RunResult& r);

// What `unifsi run` prints at its end: each probe's final value of every
// recorded component with its unit (a transient run's largest magnitude and
// its time too), and where the scene is a case with an analytic answer
// (references.hpp) that answer and the difference in percent.
std::string resultBlock(const Scene& scene, const RunResult& r);

}  // namespace unifsi
