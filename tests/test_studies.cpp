// A shortened run of each study: the outputs exist, have the documented
// format, and hold finite numbers in a plausible range.
#include "time_schemes.hpp"
#include "io/fields.hpp"
#include "catch.hpp"
#include <functional>
#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using json = nlohmann::json;

namespace {
// Runs build/<study> --quick into build/<dir> (the tests run in build/; the
// studies read studies/scenes/ from the top).
void runQuick(const std::string& study, const std::string& dir) {
    const std::string b = std::filesystem::current_path().filename().string();  // build/ (build-asan/ for make asan)
    const std::string cmd = "cd .. && rm -rf " + b + "/" + dir + " && " + b + "/" + study + " --quick --out " + b + "/" + dir + " 2>/dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
}

struct Csv {
    std::string header;
    std::vector<std::vector<std::string>> rows;
};
Csv readCsv(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in.good());
    Csv c;
    std::getline(in, c.header);
    for (std::string line; std::getline(in, line);) {
        std::stringstream ss(line);
        std::vector<std::string> f;
        for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
        c.rows.push_back(f);
    }
    return c;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// Each file of one folder byte for byte the same as in the other, and not empty.
void checkSameFiles(const std::string& a, const std::string& b, std::initializer_list<const char*> files) {
    for (const char* f : files) {
        INFO(f);
        std::ifstream x(a + "/" + f), y(b + "/" + f);
        std::stringstream sa, sb;
        sa << x.rdbuf();
        sb << y.rdbuf();
        CHECK(!sa.str().empty());
        CHECK(sa.str() == sb.str());
    }
}
}  // namespace

TEST_CASE("study_beam --quick writes Table 2 in the documented format", "[study]") {
    runQuick("study_beam", "test-reports/beam");
    const Csv t = readCsv("test-reports/beam/table2.csv");
    CHECK(t.header == "beam,mesh,analytic_max_m,paper_max_m,predicted_max_m,max_diff_pct,analytic_freq_hz,paper_freq_hz,"
                      "predicted_freq_hz,freq_diff_pct");
    std::vector<std::string> beams;
    for (const auto& f : t.rows) {
        REQUIRE(f.size() == 10);
        beams.push_back(f[0]);
        for (int k : {2, 3, 4, 5, 6, 7, 8, 9}) CHECK(std::isfinite(std::stod(f[k])));
        double analyticMax = std::stod(f[2]), predictedMax = std::stod(f[4]);
        double analyticF = std::stod(f[6]), predictedF = std::stod(f[8]);
        // Coarse and short, but the physics must be there: within 40% of beam theory.
        CHECK(predictedMax > 0.6 * analyticMax);
        CHECK(predictedMax < 1.4 * analyticMax);
        CHECK(predictedF > 0.6 * analyticF);
        CHECK(predictedF < 1.4 * analyticF);
    }
    CHECK(beams == std::vector<std::string>{"10x5", "20x5", "40x5"});
    // The extended table: one row per beam, plane and quantity, finite values on every mesh run.
    const Csv e = readCsv("test-reports/beam/table2_extended.csv");
    CHECK(e.header == "beam,plane,quantity,dx0_m,value_dx0,value_dx0_2,value_dx0_4,value_dx0_8,finest_change_pct,"
                      "observed_order,richardson,beam_theory,timoshenko,paper_predicted,coarse_error_pct,theory_error_pct");
    for (const auto& f : e.rows) {
        REQUIRE(f.size() >= 12);
        for (int k : {4, 5, 6}) CHECK(std::stod(f[k]) > 0);
        CHECK(std::stod(f[11]) > 0);  // the beam-theory reference
    }
    CHECK(e.rows.size() == 18);
    // The cell-pressure closure's tables: Table 2's three runs (max, frequency)
    // and the extended table's 18 rows, every value run finite and positive.
    const Csv cp = readCsv("test-reports/beam/cell_pressure.csv");
    CHECK(cp.rows.size() == 6 + 18);
    for (const auto& f : cp.rows) {
        INFO(f[0] << " " << f[1] << " " << f[2] << " " << f[3]);
        REQUIRE(f.size() >= 5);
        CHECK(std::stod(f[4]) > 0);
    }
    for (const char* f : {"table2.md", "cell_pressure.md", "table2.tex", "table2_extended.md", "fig8_beam10x5.csv", "fig9_beam40x5.csv", "README.md",
                          "fig_deformed_sxx.png", "fig_deformed_sxx.svg", "fig_pressure_conditions.png", "anim_beam40x5.gif"})
        CHECK(exists(std::string("test-reports/beam/") + f));
    // The pictures' runs leave their VTK frames (every 2.5 ms of 0.4 s: 161 frames).
    CHECK(unifsi::readPvd("test-reports/beam/runs/picture-20x5-displacement/fields.pvd").size() == 161);
}

TEST_CASE("study_dissipation --quick writes the loss table in the documented format", "[study]") {
    runQuick("study_dissipation", "test-dissipation");
    const Csv t = readCsv("test-dissipation/dissipation.csv");
    CHECK(t.header == "run,formulation,scheme,strategy,dt_s,span_s,frequency_hz,loss_pct,amplitude_loss_pct,"
                      "predicted_loss_pct,paper_loss_pct,steps,wall_s,diverged");
    for (const auto& f : t.rows) {
        REQUIRE(f.size() >= 12);
        const double freq = std::stod(f[6]), loss = std::stod(f[7]), predicted = std::stod(f[9]);
        INFO(f[0]);
        // The coarse 20x5 mesh: the fundamental within 40% of beam theory (3.35 Hz).
        CHECK(freq > 0.6 * 3.35);
        CHECK(freq < 1.4 * 3.35);
        CHECK(std::isfinite(loss));
        CHECK(loss > -5);
        CHECK(loss < 100);
        // Converged (coupled) runs over ~2 periods: the scheme's damping is a
        // fraction of a percent, and the envelope of a multi-mode response
        // reads it to within a point.
        if (f[3].rfind("coupled", 0) == 0) CHECK(std::abs(loss - predicted) < 1.0);
    }
    CHECK(t.rows.size() == 14);  // Figure 4's run; 4 per closure (nm, tb, cp) and nm's 100 s span
    for (const char* f : {"dissipation.md", "fig4_formulations.csv", "fig5_euler_bdf2.csv", "fig6_time_step.csv",
                          "fig7_euler1e-5_bdf2.csv"})
        CHECK(exists(std::string("test-dissipation/") + f));
}

// The job-list path (--emit-jobs, GNU parallel, --collect) against the study
// running its own runs: the same tables, to the byte (the same program makes
// each run, `unifsi run` instead of the study's process).
TEST_CASE("a study's job list run by GNU parallel gives the tables of the study's own runs", "[study][jobs]") {
    const std::string b = std::filesystem::current_path().filename().string();
    auto sh = [&](const std::string& cmd) { return std::system(("cd .. && " + cmd + " >/dev/null 2>&1").c_str()); };
    REQUIRE(sh("rm -rf " + b + "/test-jobs " + b + "/test-jobs-self " + b + "/test-jobs.txt " + b + "/test-jobs.txt.d") == 0);
    const std::string study = b + "/study_cylinder --quick --out " + b + "/test-jobs";
    CHECK(sh(study + " --collect") != 0);  // nothing run yet: refused, the missing runs named
    REQUIRE(sh(study + " --emit-jobs " + b + "/test-jobs.txt") == 0);
    std::ifstream list("test-jobs.txt");
    int lines = 0;
    for (std::string l; std::getline(list, l);) lines += l.rfind("sh studies/run_job.sh ", 0) == 0;
    CHECK(lines == 40);  // 4 variants x (2 grids x 2 meshes + 6 tubes)
    REQUIRE(sh("parallel --jobs 2 < " + b + "/test-jobs.txt") == 0);
    REQUIRE(sh(study + " --collect") == 0);
    // A run made by another build (its summary says so) is refused by --collect, named.
    {
        const std::string run = "test-jobs/runs/conv-displacement-orthogonal-4/summary.json";
        std::ifstream in(run);
        REQUIRE(in.good());
        json s = json::parse(in);
        in.close();
        const std::string mine = s["build"].get<std::string>();
        s["build"] = "clang++ 99; -Ofast";
        std::ofstream(run) << s.dump();
        CHECK(std::system(("cd .. && " + study + " --collect 2> " + b + "/test-jobs.err >/dev/null").c_str()) != 0);
        std::ifstream err("test-jobs.err");
        std::stringstream e;
        e << err.rdbuf();
        INFO(e.str());
        CHECK(e.str().find("made by another program") != std::string::npos);
        CHECK(e.str().find("conv-displacement-orthogonal-4") != std::string::npos);
        CHECK(e.str().find("clang++ 99; -Ofast") != std::string::npos);
        s["build"] = mine;
        std::ofstream(run) << s.dump();
        CHECK(sh(study + " --collect") == 0);
    }
    REQUIRE(sh(b + "/study_cylinder --quick --out " + b + "/test-jobs-self") == 0);
    checkSameFiles("test-jobs", "test-jobs-self", {"convergence.csv", "interface.csv", "profiles_45deg.csv", "convergence.md", "README.md"});
}

// The exercises take the same job-list arguments: exercise 05's runs as a
// list run by a plain shell, then --collect, give its own tables.
TEST_CASE("an exercise's job list gives the tables of the exercise's own runs", "[study][jobs][exercise]") {
    const std::string b = std::filesystem::current_path().filename().string();
    auto sh = [&](const std::string& cmd) { return std::system(("cd .. && " + cmd + " >/dev/null 2>&1").c_str()); };
    REQUIRE(sh("rm -rf " + b + "/test-ex-jobs " + b + "/test-ex-self " + b + "/test-ex-jobs.txt " + b + "/test-ex-jobs.txt.d") == 0);
    const std::string ex = b + "/exercises/05-stability --quick --out " + b + "/test-ex-jobs";
    REQUIRE(sh(ex + " --emit-jobs " + b + "/test-ex-jobs.txt") == 0);
    CHECK(sh(ex + " --collect") != 0);  // nothing run yet
    REQUIRE(sh("sh -e " + b + "/test-ex-jobs.txt") == 0);
    REQUIRE(sh(ex + " --collect") == 0);
    REQUIRE(sh(b + "/exercises/05-stability --quick --out " + b + "/test-ex-self") == 0);
    checkSameFiles("test-ex-jobs", "test-ex-self", {"stability.csv", "stability.md"});
}

TEST_CASE("study_cylinder --quick writes the convergence and interface tables", "[study][cylinder]") {
    runQuick("study_cylinder", "test-cylinder");
    const Csv t = readCsv("test-cylinder/interface.csv");
    CHECK(t.header.rfind("h_over_ri,psi_over_pfi_analytic,", 0) == 0);
    for (const auto& f : t.rows) {
        REQUIRE(f.size() == 11);
        std::vector<double> v;
        for (const auto& x : f) v.push_back(std::stod(x));
        INFO("h/r_i " << v[0]);
        // Coarse (4 radial cells) but the physics must be there: the pressure
        // ratio of thin tubes (h/r_i <= 0.1, the paper's point) within 3% of
        // Eq. 17 (measured at most 1.9%) and of the right sign for every tube,
        // the hoop ratio within 20% (measured at most 15%, at h/r_i = 2).
        for (int k : {2, 3, 4, 9}) {  // traction balance, normal momentum, displacement, cell pressure
            CHECK(v[k] * v[1] > 0);
            if (v[0] <= 0.1) CHECK(std::abs(v[k] / v[1] - 1) < 0.03);
        }
        for (int k : {6, 7, 8}) CHECK(std::abs(v[k] / v[5] - 1) < 0.2);
        // Cell pressure: its boundary cells' pressure (and so s_tt there) is
        // first order, with a larger constant on coarse thick walls (measured
        // 21% at h/r_i = 2 on 4 cells; the first ring's p converges as 1/nr
        // there: 28.5% -> 3.5% off Eq. 17 from 8 to 64 radial cells, traction
        // balance 6.1% -> 3.0%, while mid-wall both are within 0.05% at 64).
        CHECK(std::abs(v[10] / v[5] - 1) < 0.25);
    }
    CHECK(t.rows.size() == 6);
    CHECK(readCsv("test-cylinder/convergence.csv").rows.size() == 16);  // 4 variants x 2 grids x 2 meshes
    CHECK(exists("test-cylinder/README.md"));
    CHECK(exists("test-cylinder/fig_hoop_stress.png"));
}

TEST_CASE("study_stability --quick writes the stability map", "[study][stability]") {
    runQuick("study_stability", "test-stability");
    const Csv t = readCsv("test-stability/stability.csv");
    CHECK(t.header == "sweep,value,formulation,pressure_bc,scheme,dt_s,courant,nx,ny,spectral_radius,growth_per_1000_steps,stable,"
                      "omega_re_rad_s,omega_im_rad_s,note");
    CHECK(t.rows.size() == 64);  // (2 Courant + 2 nu + 1 aspect + 1 slenderness + 2 E) x 4 variants x 2 schemes
    int refused = 0;
    for (const auto& f : t.rows) {
        REQUIRE(f.size() >= 12);
        INFO(f[0] << " " << f[1] << " " << f[2] << " " << f[4]);
        // Refused at nu = 0.5 in plane strain: the displacement formulation
        // (lambda infinite) and the normal-momentum condition (pressure level free).
        if (f[9].empty()) {
            ++refused;
            CHECK(f[1] == "0.5");
            CHECK((f[2] == "displacement" || f[3] == "normal-momentum"));
            continue;
        }
        // Euler on the displacement formulation damps every mode (radius < 1).
        if (f[2] == "displacement" && f[4] == "euler") CHECK(std::stod(f[9]) < 1.0);
        CHECK(std::stod(f[9]) > 0.0);
    }
    CHECK(refused == 4);
    // The time runs: the coupled equations stay bounded at Courant number 10;
    // the paper's segregated 2x4 loops with normal momentum diverge there.
    const Csv r = readCsv("test-stability/runs.csv");
    CHECK(r.header == "run,group,courant,dt_s,nu,steps,bounded,growth_per_period,frequency_hz,peaks,mean_drift,outer_mean,outer_max,"
                      "outer_worst_residual,outer_unconverged,wall_s,tip_final_m,note");
    int coupled = 0;
    for (const auto& f : r.rows) {
        INFO(f[0]);
        if (f[0].find("-coupled-") != std::string::npos && f[0].find("courant10") != std::string::npos) {
            ++coupled;
            CHECK(f[6] == "yes");
        }
        if (f[0] == "vp-normal-momentum-piso-2x4-euler-courant10") CHECK(f[6] == "no");
    }
    CHECK(coupled == 8);
}

TEST_CASE("study_tradeoff --quick: the runs' table, and Euler's extra loss as the time-scheme theory predicts", "[study][tradeoff]") {
    runQuick("study_tradeoff", "test-reports/tradeoff");
    const Csv t = readCsv("test-reports/tradeoff/tradeoff.csv");
    CHECK(t.header == "run,variant,formulation,strategy,scheme,dt_s,mesh,nx,ny,wall_s,frequency_hz,max_deflection_m,"
                      "envelope_loss_pct,err_frequency_pct,err_max_pct,err_envelope_points,err_all,front_frequency,front_max,"
                      "front_envelope,front_all,note");
    CHECK(t.rows.size() == 32);  // 2 meshes x 3 variants x 2 schemes x 2 dt, and 8 segregated runs
    CHECK(exists("test-reports/tradeoff/front.md"));
    auto row = [&](const std::string& name) -> const std::vector<std::string>& {
        for (const auto& r : t.rows)
            if (r[0] == name) return r;
        FAIL("no run " << name);
        return t.rows.front();
    };
    // Over the first period the Euler step loses more of the peak than BDF2 by
    // the fundamental's own damping (BDF2's is negligible at omega dt = 0.02;
    // the mesh error is the same in both and cancels), plus the damping of the
    // higher bending modes' share of the first peak, which Euler damps some 6
    // times faster per period and BDF2 hardly: a few percent of the peak at most,
    // so at most half a point more here.
    using namespace unifsi::analytic;
    const double dt = 1e-3;
    for (auto [variant, kind] : {std::pair{std::string("displacement"), SchemeKind::displacementEuler},
                                 std::pair{std::string("vp-traction-balance"), SchemeKind::velocityPressureEuler}}) {
        const auto& e = row(variant + "-euler-dt0.001-40x10");
        const auto& b = row(variant + "-bdf2-dt0.001-40x10");
        const double f = std::stod(e[10]), measured = std::stod(e[12]) - std::stod(b[12]);
        const double predicted = 100 * (stepResponsePeakLoss(kind, 2 * M_PI * f, dt, 1 / f) -
                                        stepResponsePeakLoss(SchemeKind::velocityPressureBDF2, 2 * M_PI * f, dt, 1 / f));
        INFO(variant << ": Euler minus BDF2 loss over one period " << measured << " points, theory " << predicted);
        CHECK(measured > predicted - 0.05);
        CHECK(measured < predicted + 0.5);
    }
}

TEST_CASE("study_layered --quick: the bar exact, the cylinder and cantilever tables, the figure", "[study][layered]") {
    runQuick("study_layered", "test-layered");
    const Csv bar = readCsv("test-layered/bar.csv");
    CHECK(bar.header.rfind("formulation,pressure_bc,strategy,max_err_u,", 0) == 0);
    REQUIRE(bar.rows.size() == 6);  // 3 variants x 2 strategies
    for (const auto& r : bar.rows) {
        REQUIRE(r.size() == 9);
        INFO(r[0] << " " << r[1] << " " << r[2]);
        const double tol = r[2] == "coupled" ? 1e-12 : 1e-9;  // round-off; the loops' tolerance
        for (int k : {3, 4, 5, 6}) CHECK(std::stod(r[k]) < tol);
    }
    const Csv cyl = readCsv("test-layered/cylinder.csv");
    CHECK(cyl.rows.size() == 6);  // 3 variants x 2 meshes
    // The cantilever: 3 variants' rows (static, frequencies) and the control, per plane
    const Csv beam = readCsv("test-layered/cantilever.csv");
    CHECK(beam.rows.size() == 2 * (3 + 3 + 2 + 2));  // displacement (3 and 3 controls), two VP variants (2 each)
    CHECK(exists("test-layered/README.md"));
    CHECK(exists("test-layered/fig_layered_cylinder.png"));
}

// The compliant channel on the quick study's coarse mesh (10 mm x 2.5 mm cells,
// water Courant number 1): the pulse's peak speed against the long-wave formula
// 1/c^2 = rho_f (1/K_f + e/(a M)).  Measured: +0.29% nearly rigid, -0.66% at
// K_f e/(a M) = 3 (half the water's speed), -0.85% at 8 (a third); bound 2%, the
// issue's, and the slowest at least 2.9 times slower than the water.
TEST_CASE("study_waves --quick: the compliant channel's wave speed within 2% of the long-wave formula", "[study][waves]") {
    runQuick("study_waves", "test-waves");
    const Csv t = readCsv("test-waves/channel.csv");
    CHECK(t.header == "case,what,compliance,pulse_ms,rho_s,e_over_a,c_exact_ms,c_ms,error_pct,slowing,wall_s");
    REQUIRE(t.rows.size() == 3);
    for (const auto& r : t.rows) {
        REQUIRE(r.size() == 11);
        INFO(r[0] << ": " << r[8] << "%");
        CHECK(std::abs(std::stod(r[8])) < 2.0);
    }
    CHECK(std::stod(t.rows[2][9]) > 2.9);
    CHECK(exists("test-waves/README.md"));
    CHECK(exists("test-waves/fig_channel_speed.png"));
    // The axisymmetric pipe (D/e = 40, K_f D/(E e) = 8, 0.5 mm x 10 mm cells): the speed against the thick-wall form
    // and Korteweg's within 2%, Joukowsky's p = rho c v within 2%, the surge about 3 times slower than in a rigid pipe
    const Csv p = readCsv("test-waves/pipe.csv");
    REQUIRE(p.rows.size() == 1);
    REQUIRE(p.rows[0].size() == 18);
    const auto& r = p.rows[0];
    INFO("pipe: c " << r[7] << " m/s, vs Korteweg " << r[8] << "%, vs thick " << r[10] << "%, Joukowsky " << r[14] << "%");
    CHECK(std::abs(std::stod(r[8])) < 2.0);
    CHECK(std::abs(std::stod(r[10])) < 2.0);
    CHECK(std::abs(std::stod(r[14])) < 2.0);
    CHECK(std::stod(r[13]) > 2.9);
    CHECK(exists("test-waves/fig_pipe_xt.png"));
}

// Job lists safe for any path (issue 39): an output folder holding ', ", $(),
// backquotes and spaces gives lines that run the study's runs into that very
// folder, under sh and GNU parallel, and execute nothing the path spells
// (before: "Unterminated quoted string", or the touch ran); a line break in
// a path is refused (a job list is one job a line).
TEST_CASE("a job list runs its scenes whatever the paths hold, and executes nothing they spell", "[study][jobs][hostile]") {
    const std::string b = std::filesystem::current_path().filename().string();
    // The test's own quoting (single quotes, ' as '\''), for std::system's shell.
    auto q = [](const std::string& s) {
        std::string w = "'";
        for (char c : s) w += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return w + "'";
    };
    auto sh = [&](const std::string& cmd) { return std::system(("cd .. && " + cmd + " >/dev/null 2>&1").c_str()); };
    const std::string odd = b + "/test-odd q'uo\"te $(touch " + b + "/PWNED1) `touch " + b + "/PWNED2` x";
    for (const char* runner : {"sh -e", "parallel --jobs 2 <"}) {
        INFO(runner);
        REQUIRE(sh("rm -rf " + q(odd) + " " + b + "/test-odd.txt " + b + "/test-odd.txt.d " + b + "/PWNED1 " + b + "/PWNED2") == 0);
        const std::string ex = b + "/exercises/05-stability --quick --out " + q(odd);
        REQUIRE(sh(ex + " --emit-jobs " + b + "/test-odd.txt") == 0);
        CHECK(sh(ex + " --collect") != 0);  // nothing run yet
        REQUIRE(sh(std::string(runner) + " " + b + "/test-odd.txt") == 0);
        CHECK(!std::filesystem::exists("PWNED1"));
        CHECK(!std::filesystem::exists("PWNED2"));
        CHECK(sh(ex + " --collect") == 0);  // every run landed in the folder named
    }
    // A line break in the folder's name: refused, named.
    const std::string broken = b + "/test-odd\nline";
    CHECK(std::system(("cd .. && " + b + "/exercises/05-stability --quick --out " + q(broken) + " --emit-jobs " + b +
                       "/test-odd2.txt >/dev/null 2> " + b + "/test-odd.err").c_str()) != 0);
    std::ifstream err("test-odd.err");
    std::stringstream e;
    e << err.rdbuf();
    CHECK(e.str().find("line break") != std::string::npos);
    std::filesystem::remove_all("test-odd\nline");
}

// A study's and an exercise's command line: whole numbers whole, a value where
// one is needed, an option once (issue 39: --jobs 2.5 and 3abc were 2 and 3).
TEST_CASE("a study's command line refuses partial numbers, missing values and repeated options", "[study][hostile]") {
    struct Bad { std::string args, fragment; };
    const std::vector<Bad> bad = {
        {"study_cylinder --jobs 2.5", "--jobs needs a whole number from 1 to 64, got \"2.5\""},
        {"study_cylinder --jobs 3abc", "--jobs needs a whole number from 1 to 64, got \"3abc\""},
        {"study_cylinder --jobs 0x2", "got \"0x2\""},
        {"study_cylinder --jobs", "--jobs needs a value"},
        {"study_cylinder --emit-jobs", "--emit-jobs needs a value"},
        {"study_cylinder --emit-jobs a.txt --emit-jobs b.txt", "--emit-jobs given twice"},
        {"study_cylinder --out a --out b", "--out given twice"},
        {"exercises/05-stability --emit-jobs", "--emit-jobs needs a value"},
        {"exercises/05-stability --out a --out b", "--out given twice"},
    };
    for (const Bad& b : bad) {
        INFO(b.args);
        const int rc = std::system(("./" + b.args + " > /dev/null 2> study-args.err").c_str());
        CHECK(WEXITSTATUS(rc) == 2);
        std::ifstream in("study-args.err");
        std::stringstream e;
        e << in.rdbuf();
        INFO(e.str());
        CHECK(e.str().find(b.fragment) != std::string::npos);
    }
}

// Results that prove themselves (issue 39): summary.json records each result
// file's size and checksum, and its own; --collect refuses a run whose
// probes.csv was edited or cut, or whose summary was edited, naming the file,
// and a plain rerun runs it again; plot refuses it too.
TEST_CASE("a tampered or truncated cached run is found: --collect names it, a rerun redoes it, plot refuses it", "[study][jobs][hostile]") {
    const std::string b = std::filesystem::current_path().filename().string();
    auto sh = [&](const std::string& cmd, const std::string& err = "/dev/null") {
        return std::system(("cd .. && " + cmd + " >/dev/null 2>" + err).c_str());
    };
    auto slurp = [](const std::string& path) {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    REQUIRE(sh("rm -rf " + b + "/test-tamper") == 0);
    const std::string ex = b + "/exercises/05-stability --quick --out " + b + "/test-tamper";
    REQUIRE(sh(ex) == 0);
    REQUIRE(sh(ex + " --collect") == 0);
    std::string run;
    for (const auto& e : std::filesystem::directory_iterator("test-tamper/runs"))
        if (std::filesystem::exists(e.path() / "probes.csv")) run = e.path().string();
    REQUIRE(!run.empty());
    const std::string probes = run + "/probes.csv", summary = run + "/summary.json", original = slurp(probes), sumText = slurp(summary);
    struct Tamper { const char* what; std::function<void()> act; const char* fragment; };
    const std::vector<Tamper> cases = {
        {"a digit of probes.csv changed", [&] { std::string t = original; t[t.find_last_of("0123456789")] ^= 1; std::ofstream(probes) << t; },
         "differs from the checksum summary.json records"},
        {"probes.csv cut to a third", [&] { std::ofstream(probes) << original.substr(0, original.size() / 3); }, "bytes, summary.json records"},
        {"summary.json's steps edited", [&] {
             std::string t = sumText;
             const size_t at = t.find("\"steps\": ");
             REQUIRE(at != std::string::npos);
             t.insert(at + 9, "1");
             std::ofstream(summary) << t;
         }, "summary.json differs from its own checksum"},
    };
    for (const Tamper& c : cases) {
        INFO(c.what);
        c.act();
        CHECK(sh(ex + " --collect", b + "/test-tamper.err") != 0);
        const std::string e = slurp("test-tamper.err");
        INFO(e);
        CHECK(e.find(c.fragment) != std::string::npos);
        CHECK(e.find(std::filesystem::path(run).filename().string()) != std::string::npos);
        CHECK(sh("./" + b + "/unifsi plot " + b + "/" + run + " --kind probes --quiet", b + "/test-tamper.err") != 0);
        CHECK(slurp("test-tamper.err").find(c.fragment) != std::string::npos);
        // A plain rerun runs it again (cached() refuses it), after which it is whole.
        REQUIRE(sh(ex) == 0);
        CHECK(slurp(probes) == original);
        CHECK(sh(ex + " --collect") == 0);
    }
}
