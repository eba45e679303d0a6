// The segregated loops' splitting error, measured against the discretisation
// error the run's mesh and step give (issue 40).
//
// A fixed number of PISO loops stops short of the step's equations; what is
// left (the splitting error) adds to the discretisation error.  Over the run's
// first K steps (K = steps/10 within [100, 5000], at most the run) three answers are
// compared at t_K:
//   - the segregated run itself;
//   - the coupled solve of the same scene (the step's equations solved exactly:
//     the answer the loops converge to), whose difference from the run is the
//     splitting error;
//   - the coupled solve with the cells halved in each direction that allows it
//     and the step doubled, whose difference from the fine coupled one (on the
//     coarse cells' means) over 2^p - 1 (p the scheme's order in time) is the
//     Richardson estimate of the fine answer's discretisation error.
// Both are max norms of the velocity per medium, over that medium's largest
// |U| in the coupled run so far: a layer moving at 4% of the wall speed is
// judged by its own amplitude.  A medium whose splitting error is larger than
// both that estimate and 0.01% of its amplitude is warned: its answer's error
// is the loops', not the mesh's.
#pragma once
#include "core/formulation.hpp"
#include "run/model.hpp"
#include "scene/scene.hpp"
#include <string>
#include <vector>

namespace unifsi {

struct SplittingCheck {
    bool applies = false;  // a transient velocity-pressure run with the segregated loops
    std::string skipped;   // why it was not made, where it applies (empty: made)
    long steps = 0;        // K: the steps compared
    bool compared = false; // the run reached step K
    std::string coarser;   // how the coarse answer was made
    double seconds = 0;    // the coupled solves' wall time (not in the run's)
    struct Medium {
        std::string name;  // mediumNames (scene.hpp)
        double amplitude = 0;        // max |U| over the medium's cells and the K steps [m/s]
        double splitting = 0;        // max |U_segregated - U_coupled| at t_K, over the amplitude
        double discretisation = 0;   // the Richardson estimate at t_K, over the amplitude
    };
    std::vector<Medium> media;
    // Below this (relative to the medium's amplitude) a splitting error is not
    // warned: 100 times under the resolution warning's 1%.
    static constexpr double kFloor = 1e-4;
    std::vector<std::string> warnings(const Scene& s) const;
};

// The coupled answers of a scene's first K steps, made before the run starts.
class SplittingReference {
public:
    // tell: say on stderr that the check runs (its steps come before the run's own).
    SplittingReference(const Scene& s, const Model& model, bool tell = false);
    // K = steps/10 within [kMinSteps, kMaxSteps]: long enough for the errors to
    // build up (one period of the shear layers' 1600-step period at 240 cells
    // and more), short enough to cost a fraction of a long run.
    static constexpr long kMinSteps = 100, kMaxSteps = 5000;
    long step() const { return check_.steps; }  // 0: nothing to compare
    // The run's velocity at step K: the splitting and discretisation errors.
    SplittingCheck compare(const Formulation& run) const;
    const SplittingCheck& check() const { return check_; }

private:
    SplittingCheck check_;
    std::vector<Vec2> fine_, coarse_;     // U of the coupled solves at t_K, per cell
    std::vector<int> parent_;             // each fine cell's coarse cell
    std::vector<int> medium_;             // each fine cell's medium (index into check_.media)
    std::vector<double> volumes_;         // the fine cells'
    double order_ = 2;                    // the scheme's order in time
};

}  // namespace unifsi
