// A run's probes (scene key probes[]): at each recorded time the displacement
// at every probe point, and what its entry asks besides (probes[].quantity):
// the velocity, the stresses (polar too on an annulus), the pressure.
// Points take the cells' values as io/interpolation.hpp gives them; a probe
// on a traction side of a solid takes the stress the traction and the side's
// displacements give (second order there; elsewhere the cells' stresses
// interpolated, first order on a fixed or a symmetry side, where the normal
// strain is not known from the condition).
#pragma once
#include "core/formulation.hpp"
#include "run/model.hpp"
#include "scene/scene.hpp"
#include <string>
#include <vector>

namespace unifsi {

struct ProbeSeries {
    std::string name;
    Vec2 point;
    int cell;
    std::vector<Vec2> values;  // D
    // What probes[].quantity adds: columns named <probe>_<column> in probes.csv.
    std::vector<std::string> columns;
    std::vector<std::vector<double>> series;  // per column, per recorded time
};

class ProbeRecorder {
public:
    ProbeRecorder(const Scene& s, const Model& model);
    // The probes' series, empty, in the scene's order (RunResult::probes).
    std::vector<ProbeSeries> series() const;
    // One record at the formulation's time: t, and each probe's values.
    void record(Formulation& form, std::vector<double>& t, std::vector<ProbeSeries>& probes);

private:
    enum class Column { Dr, Dt, Ux, Uy, sxx, syy, sxy, szz, vonmises, srr, stt, srt, p };
    const Scene& scene_;
    const Model& model_;
    std::vector<int> cells_;
    std::vector<int> tractionFace_;            // the traction side's face a probe lies on, or -1
    std::vector<std::vector<Column>> columns_;  // per probe, in probes.csv order
    bool needStress_ = false, needVelocity_ = false;
    std::vector<double> sxx_, syy_, sxy_, szz_, vm_, pr_, ux_, uy_;  // per cell, for the probes that ask
};

}  // namespace unifsi
