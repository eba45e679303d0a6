#include "run/run.hpp"
#include "core/allocations.hpp"
#include "formulations/displacement_solver.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include "strategies/partitioned_step.hpp"
#include "io/fields.hpp"
#include "io/interpolation.hpp"
#include "media/materials.hpp"
#include "scene/references.hpp"
#include "io/output.hpp"
#include "core/memory.hpp"
#include "scene/resources.hpp"
#include "io/signal.hpp"
#include "run/splitting_check.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <unistd.h>

const char* unifsiVersion();
const char* unifsiSourceHash();
const char* unifsiBuild();

namespace unifsi {

namespace {

class Progress {
public:
    Progress(bool enabled, long total) : enabled_(enabled && ::isatty(2)), total_(total), start_(clock::now()), last_(start_) {}
    void update(long step, double t) {
        if (!enabled_) return;
        auto now = clock::now();
        if (now - last_ < std::chrono::milliseconds(500)) return;
        last_ = now;
        double el = std::chrono::duration<double>(now - start_).count();
        if (el < 2.0) return;
        double left = el * (total_ - step) / std::max(1L, step);
        std::fprintf(stderr, "\r  step %ld/%ld  t = %.6g s  %5.1f%%  about %.0f s left   ", step, total_,
                     t, 100.0 * step / total_, left);
        shown_ = true;
    }
    ~Progress() {
        if (shown_) std::fprintf(stderr, "\n");
    }

private:
    using clock = std::chrono::steady_clock;
    bool enabled_, shown_ = false;
    long total_;
    clock::time_point start_, last_;
};

// The VTK frames of a run, written as it goes: each .vts whole, and the
// collection rewritten to list the frames so far (so a run stopped at any
// moment leaves a .pvd whose every file exists).
class FrameWriter {
public:
    FrameWriter(const ResultDir* dir, const Scene& s, const Model& model)
        : dir_(dir), scene_(s), mesh_(model.mesh), sides_(model.sides), media_(model.media) {
        if (dir_) makeDirectories(dir_->path() + "/fields");
    }
    // final: the run's last frame (written, or listed if it was written just before).
    void write(Formulation& form, long step, bool final = false) {
        if (!dir_) return;
        if (lastStep_ == step) {
            if (final) dir_->write("fields.pvd", pvdText(entries_));
            return;
        }
        form.prepareOutput();
        const FieldFrame fr = fieldFrame(mesh_, scene_.material, form, sides_, scene_.mesh.type == MeshType::annulus, step, &media_);
        char name[40];
        std::snprintf(name, sizeof name, "fields/step_%010ld.vts", step);
        dir_->write(name, vtsText(mesh_, fr));
        entries_ += pvdEntry(fr.t, name);
        ++count_;
        lastStep_ = step;
        // The collection at most once a second (renaming over a file makes the
        // file system flush it: a cost per frame), and at the end.
        const auto now = std::chrono::steady_clock::now();
        if (final || now - listed_ > std::chrono::seconds(1)) {
            dir_->write("fields.pvd", pvdText(entries_));
            listed_ = now;
        }
    }
    long count() const { return count_; }

private:
    const ResultDir* dir_;
    const Scene& scene_;
    const Mesh& mesh_;
    const Constraints& sides_;
    const Materials& media_;
    std::string entries_;  // the collection's, one line per frame
    long count_ = 0, lastStep_ = -1;
    std::chrono::steady_clock::time_point listed_{};
};

}  // namespace

namespace {

// One run of a scene: the static solve or the time loop over the model, the
// probes recorded as it goes, then what the run reports besides them.
class Run {
public:
    Run(const Scene& s, bool progress, const ResultDir* dir)
        : s_(s), progress_(progress), model_(s), form_(makeFormulation(s, model_)), probes_(s, model_),
          frames_(dir, s, model_) {
        r_.probes = probes_.series();
    }

    RunResult operator()() {
        // The segregated loops' splitting error (splitting_check.hpp): the coupled
        // answers of the first steps, made before the clock starts.
        const SplittingReference splitting(s_, model_, progress_);
        r_.splitting = splitting.check();
        start_ = std::chrono::steady_clock::now();
        if (s_.time.steady)
            solveStatic();
        else
            march(splitting);
        finish();
        return std::move(r_);
    }

private:
    const Scene& s_;
    const bool progress_;
    const Model model_;
    std::unique_ptr<Formulation> form_;
    ProbeRecorder probes_;
    FrameWriter frames_;
    RunResult r_;
    std::chrono::steady_clock::time_point start_;
    long outerSum_ = 0, stepNumber_ = 0;

    void record() { probes_.record(*form_, r_.t, r_.probes); }

    // A step's outer iterations, and whether it converged.
    void account(const StepInfo& info) {
        outerSum_ += info.outer;
        r_.maxOuter = std::max(r_.maxOuter, info.outer);
        r_.worstResidual = std::max(r_.worstResidual, info.residual);
        if (!info.converged) {
            if (r_.unconvergedSteps++ == 0) r_.firstUnconvergedStep = stepNumber_;
            r_.worstUnconvergedResidual = std::max(r_.worstUnconvergedResidual, info.residual);
        }
    }

    void solveStatic() {
        r_.steps = 0;
        try {
            account(form_->solveSteady());
            record();
        } catch (const IoError&) {
            throw;
        } catch (const InputError&) {
            throw;
        } catch (const std::runtime_error& e) {
            // A factorisation or an iterative solve that failed: summary.json
            // says so (no probe values: there is no solution to record).
            r_.divergence = std::string("the static solve failed: ") + e.what();
            r_.solverFailed = true;
        } catch (const std::bad_alloc&) {
            r_.divergence = "the static solve failed: out of memory (lower the mesh, or see --max-memory)";
            r_.solverFailed = true;
        }
    }

    // The time loop.  A run that diverges or whose solve fails stops there,
    // keeping what was recorded: the caller reports the failure and may still
    // plot the run up to it.
    void march(const SplittingReference& splitting) {
        const Scene& s = s_;
        Formulation& form = *form_;
        startState(s, model_.mesh, form);
        record();  // t = 0: at rest, or the initial state
        if (s.fieldsEvery > 0) frames_.write(form, 0);
        Progress bar(progress_, s.time.steps);
        const double size = s.mesh.extent();
        long n = 1;
        try {
            for (; n <= s.time.steps; ++n) {
                // solver.propagate: the steps up to the next recorded one but one
                // at once (after the first two, whose systems differ for BDF2).
                if (s.propagate && n > 2 && n % s.probeEvery == 1 && n + s.probeEvery - 1 <= s.time.steps) {
                    form.advanceMany(s.probeEvery - 1);
                    r_.propagated = true;
                    for (long k = 0; k < s.probeEvery - 1; ++k) account(StepInfo{1, 0.0, true});
                    n += s.probeEvery - 1;
                }
                stepNumber_ = n;
                const long before = heapAllocations();
                account(form.advance());
                if (n > 2) r_.laterStepAllocations += heapAllocations() - before;
                // The first two steps include one-off work (the coupled strategy
                // factorises its systems then: BDF2 starts with its own).
                if (n == 2) r_.firstStepsSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
                if (n == splitting.step()) {
                    r_.splitting = splitting.compare(form);
                    for (auto& w : r_.splitting.warnings(s)) r_.warnings.push_back(std::move(w));
                }
                if (n % s.probeEvery == 0 || n == s.time.steps) {
                    record();
                    for (const auto& p : r_.probes)
                        if (!(p.values.back().norm() < 1e3 * size))
                            throw DivergenceError("the run diverged: probe \"" + p.name + "\" moved more than 1000 times the domain size at t = " +
                                                  std::to_string(form.time()) + " s");
                }
                if (s.fieldsEvery > 0 && n % s.fieldsEvery == 0) frames_.write(form, n);
                bar.update(n, form.time());
            }
            r_.steps = s.time.steps;
        } catch (const DivergenceError& e) {
            r_.divergence = e.what();
            r_.steps = std::min(n, s.time.steps);
        } catch (const IoError&) {
            throw;  // the results cannot be written: exit status 3
        } catch (const InputError&) {
            throw;
        } catch (const std::runtime_error& e) {
            // Any other failure of a step (a factorisation, an iterative
            // solve): the same, the records up to it kept.
            r_.divergence = std::string("the solver failed at step ") + std::to_string(n) + ": " + e.what();
            r_.steps = std::min(n, s.time.steps);
            r_.solverFailed = true;
        } catch (const std::bad_alloc&) {
            r_.divergence = std::string("the solver failed at step ") + std::to_string(n) +
                            ": out of memory (lower the mesh, or see --max-memory)";
            r_.steps = std::min(n, s.time.steps);
            r_.solverFailed = true;
        }
    }

    // What the run reports besides its probes: the time, the solve used, the
    // partitioned coupling's interface, the final fields, the pressure drift.
    void finish() {
        const Scene& s = s_;
        Formulation& form = *form_;
        RunResult& r = r_;
        if (s.fundamentalFrequency) r.fundamentalFrequency = form.fundamentalFrequency();
        r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        r.meanOuter = double(outerSum_) / std::max(1L, s.time.steady ? 1L : r.steps);
        if (const CoupledStep* c = form.coupledStep()) {
            r.coupledSolve = c->factorisation();
            r.krylovIterations = c->meanIterations();
        }
        if (const PartitionedStep* p = form.partitionedStep(); p && !p->spectrum().eigenvalues.empty()) {
            const InterfaceSpectrum& sp = p->spectrum();
            r.partitioned = {true, sp.size, sp.eigenvalues.front(), sp.complete, sp.relaxationLimit(),
                             p->controls().aitken ? std::nan("") : sp.factor(p->controls().relaxation), p->firstFactor(), sp.describe()};
        }
        form.prepareOutput();
        frames_.write(form, r.steps, true);  // the final fields (unless just written), and the whole collection
        r.frames = frames_.count();
        r.fieldsCsv = fieldsCsv(model_.mesh, fieldFrame(model_.mesh, s.material, form, model_.sides,
                                                        s.mesh.type == MeshType::annulus, r.steps, &model_.media));
        if (const std::vector<double> pc = form.constitutivePressure(); !pc.empty() && s.material.compressibility() > 0) {
            const std::vector<double> p = form.pressure();
            double drift = 0, scale = 0;
            for (size_t i = 0; i < pc.size(); ++i) {
                drift = std::max(drift, std::abs(p[i] - pc[i]));
                scale = std::max(scale, std::abs(p[i]));
            }
            r.pressureDrift = drift;
            r.pressureDriftRelative = scale > 0 ? drift / scale : 0.0;
        }
    }
};

}  // namespace

RunResult runScene(const Scene& s, bool progress, const ResultDir* dir) { return Run(s, progress, dir)(); }

nlohmann::json summaryOf(const Scene& s, const RunResult& r) {
    json j;
    j["program"] = "unifsi";
    j["version"] = unifsiVersion();
    j["source_hash"] = unifsiSourceHash();  // of solver/ and analytic/: what computed this run
    j["build"] = unifsiBuild();             // the compiler and the flags that change rounding
    j["scene"] = s.resolved;
    j["cells"] = s.mesh.nx * s.mesh.ny;
    j["steps"] = r.steps;
    j["wall_time_s"] = r.wallSeconds;
    if (const double peak = peakResidentBytes(); std::isfinite(peak)) j["peak_memory_mb"] = peak / 1048576.0;
    if (r.steps > 0) j["wall_time_per_step_us"] = 1e6 * r.wallSeconds / r.steps;
    if (r.steps > 2) {
        j["wall_time_first_two_steps_s"] = r.firstStepsSeconds;
        j["wall_time_per_later_step_us"] = 1e6 * (r.wallSeconds - r.firstStepsSeconds) / (r.steps - 2);
        if (!r.propagated) j["heap_allocations_per_later_step"] = double(r.laterStepAllocations) / (r.steps - 2);
    }
    j["strategy"] = {{"requested", s.strategyChoice},
                     {"used", s.solver.partitioned.on ? "partitioned" : s.solver.strategy == Strategy::coupled ? "coupled" : "segregated"},
                     {"estimated_memory_mb", s.memoryEstimateBytes / 1048576.0},
                     {"memory_limit_mb", s.maxMemoryBytes / 1048576.0}};
    if (!s.strategyReason.empty()) j["strategy"]["reason"] = s.strategyReason;
    if (!r.coupledSolve.empty()) {
        j["strategy"]["coupled_solve"] = r.coupledSolve;
        if (r.krylovIterations > 0) j["strategy"]["krylov_iterations_per_solve"] = r.krylovIterations;
    }
    if (r.partitioned.on) {
        json pj = {{"interface_unknowns", r.partitioned.interfaceUnknowns},
                   {"dominant_eigenvalue", {r.partitioned.dominant.real(), r.partitioned.dominant.imag()}},
                   {"spectrum", r.partitioned.complete ? "complete" : "dominant (power iteration)"},
                   {"relaxation_limit", r.partitioned.relaxationLimit}};
        if (std::isfinite(r.partitioned.predictedFactor)) pj["predicted_factor"] = r.partitioned.predictedFactor;
        if (std::isfinite(r.partitioned.measuredFactor)) pj["measured_factor_first_step"] = r.partitioned.measuredFactor;
        j["strategy"]["partitioned"] = pj;
    }
    j["outer_iterations"] = {{"mean", r.meanOuter}, {"max", r.maxOuter}, {"unconverged", r.unconvergedSteps},
                             {"worst_residual", r.worstResidual}};
    if (r.unconvergedSteps > 0) {
        j["outer_iterations"]["first_unconverged_step"] = r.firstUnconvergedStep;
        j["outer_iterations"]["worst_unconverged_residual"] = r.worstUnconvergedResidual;
    }
    j["field_frames"] = r.frames;
    if (r.splitting.applies) {
        json sj;
        if (!r.splitting.skipped.empty() || !r.splitting.compared) {
            sj["skipped"] = r.splitting.skipped.empty() ? "the run stopped before step " + std::to_string(r.splitting.steps)
                                                        : r.splitting.skipped;
        } else {
            sj = {{"steps", r.splitting.steps}, {"coarser", r.splitting.coarser}, {"wall_time_s", r.splitting.seconds}};
            json media = json::array();
            for (const auto& m : r.splitting.media)
                media.push_back({{"medium", m.name}, {"amplitude_ms", m.amplitude}, {"splitting", m.splitting},
                                 {"discretisation", m.discretisation}});
            sj["media"] = media;
        }
        j["strategy"]["splitting_check"] = sj;
    }
    json warnings = s.warnings;
    for (const auto& w : r.warnings) warnings.push_back(w);
    j["warnings"] = warnings;
    j["verdict"] = verdictOf(s, r).failed ? "failed" : "ok";
    if (std::isfinite(r.fundamentalFrequency)) j["fundamental_frequency_hz"] = r.fundamentalFrequency;
    if (!r.divergence.empty()) j["diverged"] = r.divergence;
    if (std::isfinite(r.pressureDrift))
        j["pressure_drift"] = {{"max_abs_pa", r.pressureDrift}, {"relative", r.pressureDriftRelative}};
    json probes = json::object();
    for (const auto& p : r.probes) {
        json pj;
        pj["point"] = {p.point.x(), p.point.y()};
        for (size_t c = 0; c < 2 + p.columns.size(); ++c) {
            if (p.values.empty()) break;  // a static solve that failed: nothing recorded
            std::vector<double> x(p.values.size());
            for (size_t i = 0; i < x.size(); ++i) x[i] = c < 2 ? p.values[i][c] : p.series[c - 2][i];
            SignalStats st = analyseSignal(r.t, x);
            json cj = {{"min", st.min}, {"max", st.max}, {"mean", st.mean}, {"final", x.back()},
                       {"periods", st.periods}};
            cj["frequency_hz"] = std::isfinite(st.frequency) ? json(st.frequency) : json(nullptr);
            // The envelope (the peak of each period): its first and last values
            // measure the numerical dissipation of a run.
            Envelope e = envelope(r.t, x, st.mean);
            if (e.peak.size() >= 2)
                cj["envelope"] = {{"peaks", e.peak.size()}, {"first_t", e.t.front()}, {"first", e.peak.front()},
                                  {"last_t", e.t.back()}, {"last", e.peak.back()}};
            pj[c == 0 ? "x" : c == 1 ? "y" : p.columns[c - 2]] = cj;
        }
        probes[p.name] = pj;
    }
    j["probes"] = probes;
    return j;
}

void writeResults(const ResultDir& dir, const Scene& s, const RunResult& r) {
    std::ostringstream csv;
    csv.precision(12);
    csv << "t";
    for (const auto& p : r.probes) {
        csv << ',' << p.name << "_x," << p.name << "_y";
        for (const auto& c : p.columns) csv << ',' << p.name << '_' << c;
    }
    csv << '\n';
    for (size_t i = 0; i < r.t.size(); ++i) {
        csv << r.t[i];
        for (const auto& p : r.probes) {
            csv << ',' << p.values[i].x() << ',' << p.values[i].y();
            for (const auto& c : p.series) csv << ',' << c[i];
        }
        csv << '\n';
    }
    dir.write("probes.csv", csv.str());
    if (!r.fieldsCsv.empty()) dir.write("fields.csv", r.fieldsCsv);
    // The summary last: its presence means the run finished and the rest is
    // whole; it records each file's size and checksum (cache, --collect and
    // plot check them: output.hpp).
    json j = summaryOf(s, r);
    json files = json::object();
    for (const auto& [name, rec] : dir.written())
        if (name != "summary.json") files[name] = {{"bytes", rec.bytes}, {"fnv1a64", rec.checksum}};
    j["files"] = files;
    j["checksum"] = fileChecksum(j.dump());  // of the summary itself, without this key
    dir.write("summary.json", j.dump(2) + "\n");
}

Verdict verdictOf(const Scene& s, const RunResult& r) {
    Verdict v;
    for (const auto& w : s.warnings) v.lines.push_back("warning: " + w);
    for (const auto& w : r.warnings) v.lines.push_back("warning: " + w);
    if (!r.divergence.empty()) {
        v.failed = true;
        v.lines.push_back("run failed: " + r.divergence);
    }
    if (r.unconvergedSteps > 0) {
        const bool piso = s.formulation == FormulationKind::velocityPressure && !s.time.steady;
        std::ostringstream o;
        o.precision(3);
        if (s.time.steady)
            o << "the static solve did not converge: residual " << r.worstUnconvergedResidual << " after " << r.maxOuter
              << " outer iterations (solver.tolerance " << s.solver.tolerance << ", solver.max_outer " << s.solver.maxOuter << ")";
        else if (s.solver.partitioned.on)
            o << r.unconvergedSteps << " of " << r.steps << " steps' partitioned iterations did not converge (first: step "
              << r.firstUnconvergedStep << "; worst residual " << r.worstUnconvergedResidual
              << ", against solver.partitioned_tolerance " << s.solver.partitioned.tolerance << " within solver.partitioned_max_iterations "
              << s.solver.partitioned.maxIterations << ")";
        else
            o << r.unconvergedSteps << " of " << r.steps << " steps did not converge (first: step "
              << r.firstUnconvergedStep << "; worst residual " << r.worstUnconvergedResidual << ", against "
              << (piso ? (s.solver.piso.tolerance > 0 ? "piso.tolerance " : "piso.residual_limit ") : "solver.tolerance ")
              << (piso ? (s.solver.piso.tolerance > 0 ? s.solver.piso.tolerance : s.solver.piso.residualLimit) : s.solver.tolerance) << ")";
        if (s.solver.partitioned.on && !s.time.steady) {
            o << ": the answer carries the interface iteration's error";
            if (r.partitioned.on) {
                o << "; " << r.partitioned.description;
                if (std::isfinite(r.partitioned.predictedFactor))
                    o << " (solver.relaxation " << s.solver.partitioned.relaxation << ": a factor " << r.partitioned.predictedFactor
                      << " per iteration)";
            }
        } else {
            o << ": the answer carries the loops' splitting error";
        }
        if (s.allowUnconverged) {
            o << " (solver.allow_unconverged: reported, not failed)";
        } else {
            v.failed = v.unconvergedRefused = true;
            o << "; use solver.strategy \"coupled\" (the converged equations), more "
              << (s.solver.partitioned.on ? "solver.partitioned_max_iterations, solver.aitken" : piso ? "piso.outer" : "solver.max_outer")
              << ", or solver.allow_unconverged to keep it";
        }
        v.lines.push_back((s.allowUnconverged ? "warning: " : "run failed: ") + o.str());
    }
    return v;
}

namespace {
std::string withUnit(double v, const std::string& unit) {
    char b[48];
    std::snprintf(b, sizeof b, "%.5g %s", v, unit.c_str());
    return b;
}
}  // namespace

std::string resultBlock(const Scene& s, const RunResult& r) {
    std::ostringstream o;
    if (r.t.empty() || s.probes.empty()) return "";
    const bool steady = s.time.steady;
    o << "results" << (steady ? " (static)" : " (t = " + withUnit(r.t.back(), "s)"));
    o << (r.divergence.empty() ? "" : ", up to where the run stopped") << ":\n";
    for (size_t k = 0; k < r.probes.size() && k < s.probes.size(); ++k) {
        const ProbeSeries& ps = r.probes[k];
        o << "  probe " << ps.name << " at (" << ps.point.x() << ", " << ps.point.y() << ") m\n";
        std::vector<std::pair<std::string, std::vector<double>>> cols;
        std::vector<double> x(ps.values.size()), y(ps.values.size());
        for (size_t i = 0; i < ps.values.size(); ++i) x[i] = ps.values[i].x(), y[i] = ps.values[i].y();
        cols.push_back({"x", x});
        cols.push_back({"y", y});
        for (size_t c = 0; c < ps.columns.size(); ++c) cols.push_back({ps.columns[c], ps.series[c]});
        for (const auto& [name, v] : cols) {
            if (v.empty()) continue;
            const std::string unit = probeColumnUnit(name);
            char line[160];
            std::snprintf(line, sizeof line, "    %-9s %s", (name == "x" || name == "y" ? "D" + name : name).c_str(),
                          withUnit(v.back(), unit).c_str());
            o << line;
            if (!steady) {
                size_t m = 0;
                for (size_t i = 0; i < v.size(); ++i)
                    if (std::abs(v[i]) > std::abs(v[m])) m = i;
                o << "  (final; largest " << withUnit(v[m], unit) << " at t = " << withUnit(r.t[std::min(m, r.t.size() - 1)], "s)");
            }
            o << "\n";
            for (const Reference& ref : references(s, s.probes[k], name)) {
                const double got = comparedValue(ref, v);
                if (!std::isfinite(got)) continue;
                o << "              " << ref.label << ": " << withUnit(ref.value, unit);
                if (ref.of == Reference::Of::peak) o << ", computed peak " << withUnit(got, unit);
                if (ref.value != 0) {
                    char d[32];
                    std::snprintf(d, sizeof d, "%+.3g %%", 100 * (got / ref.value - 1));
                    o << " (difference " << d << ")";
                } else {
                    o << " (difference " << withUnit(got, unit) << ")";
                }
                o << "\n";
            }
        }
    }
    return o.str();
}

}  // namespace unifsi
