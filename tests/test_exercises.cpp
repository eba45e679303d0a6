// The classroom exercises in their quick form (build/exercises/NN-name
// --quick --answers): each writes its tables and its answer key, and the key's
// central numbers agree with the theory the worksheet teaches.
#include "catch.hpp"
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include "observed_order.hpp"

using unifsi::analytic::observedOrder;

namespace {

// Runs the exercise from the top folder (it reads its scene from there) into build/test-exercises/NAME.
// extra: the worksheet's own --set arguments for a task (into NAME-TAG).
std::string runExercise(const std::string& name, const std::string& extra = "", const std::string& tag = "") {
    const std::string b = std::filesystem::current_path().filename().string();  // build/ (build-asan/ for make asan)
    const std::string dir = "test-exercises/" + name + (tag.empty() ? "" : "-" + tag), out = b + "/" + dir;
    const std::string cmd = "cd .. && rm -rf " + out + " && " + b + "/exercises/" + name + " --quick --answers --out " + out +
                            (extra.empty() ? "" : " " + extra) + " 2>/dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    REQUIRE(std::filesystem::exists(dir + "/answers.md"));
    return dir;
}

// A CSV by header name: rows of fields.
struct Table {
    std::vector<std::string> names;
    std::vector<std::vector<std::string>> rows;
    std::string at(size_t row, const std::string& column) const {
        for (size_t k = 0; k < names.size(); ++k)
            if (names[k] == column) return rows.at(row).at(k);
        FAIL("no column " << column);
        return "";
    }
    double number(size_t row, const std::string& column) const { return std::stod(at(row, column)); }
};
Table readTable(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in.good());
    Table t;
    std::string line, f;
    std::getline(in, line);
    for (std::stringstream h(line); std::getline(h, f, ',');) t.names.push_back(f);
    while (std::getline(in, line)) {
        std::vector<std::string> r;
        for (std::stringstream s(line); std::getline(s, f, ',');) r.push_back(f);
        t.rows.push_back(r);
    }
    return t;
}

}  // namespace

TEST_CASE("exercise 01: the observed order and Richardson's value against Eq. 19", "[exercise]") {
    const std::string dir = runExercise("01-cantilever");
    const Table t = readTable(dir + "/deflection.csv");
    REQUIRE(t.rows.size() == 3);  // ny = 8, 16, 32
    const double d1 = t.number(0, "tip_deflection_m"), d2 = t.number(1, "tip_deflection_m"), d3 = t.number(2, "tip_deflection_m");
    const double p = observedOrder(d2 - d1, d3 - d2), richardson = d3 + (d3 - d2) / (std::pow(2.0, p) - 1);
    // Eq. 19 for this beam (plane stress, L = 10, h = 1, E = 4e9, nu = 0.3, tau = 1e5):
    // 4 tau L^3/(E h^2) [1 + 3/4 (1 + nu)(h/L)^2].
    const double timoshenko = 4 * 1e5 * 1000 / 4e9 * (1 + 0.75 * 1.3 * 0.01);
    INFO("observed order " << p << ", Richardson " << richardson << " m, Eq. 19 " << timoshenko << " m");
    // Second-order method, lowered by the clamped corners' singularity (measured 1.62).
    CHECK(p > 1.2);
    CHECK(p < 2.2);
    // Eq. 19 lets the clamped section warp; the scene clamps it whole: 0.43% stiffer, measured.
    CHECK(std::abs(richardson / timoshenko - 1) < 0.01);
    CHECK(t.number(2, "observed_order") == Approx(p).epsilon(1e-3));
}

TEST_CASE("exercise 01, task 4 as the worksheet runs it (SET='mesh.length=20'): the tip's deflection, not the midpoint's",
          "[exercise]") {
    const std::string dir = runExercise("01-cantilever", "--set mesh.length=20", "task4");
    const Table t = readTable(dir + "/deflection.csv");
    REQUIRE(t.rows.size() == 3);
    const double d1 = t.number(0, "tip_deflection_m"), d2 = t.number(1, "tip_deflection_m"), d3 = t.number(2, "tip_deflection_m");
    const double p = observedOrder(d2 - d1, d3 - d2), richardson = d3 + (d3 - d2) / (std::pow(2.0, p) - 1);
    // Eq. 19 at L = 20 m: 4 tau L^3/(E h^2) [1 + 3/4 (1 + nu)(h/L)^2] = 0.801950 m (the midpoint's
    // deflection, which a probe left at x = 10 m reads, is 0.251 m).
    const double timoshenko = 4 * 1e5 * 8000 / 4e9 * (1 + 0.75 * 1.3 / 400);
    INFO("Richardson " << richardson << " m, Eq. 19 " << timoshenko << " m");
    // The whole clamped section is stiffer than Eq. 19's warping one, by less at L/h = 20 than at 10 (0.43%).
    CHECK(richardson < timoshenko);
    CHECK(std::abs(richardson / timoshenko - 1) < 0.004);
}

TEST_CASE("exercise 04: Euler's loss per period within 1 point of its amplification factor, BDF2's below the resolution",
          "[exercise]") {
    const std::string dir = runExercise("04-damping");
    const Table t = readTable(dir + "/damping.csv");
    REQUIRE(t.rows.size() == 8);  // 2 formulations x 2 schemes x 2 steps
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const double measured = t.number(r, "measured_loss_per_period_pct"), predicted = t.number(r, "predicted_loss_per_period_pct");
        INFO(t.at(r, "formulation") << ", " << t.at(r, "scheme") << ", dt " << t.at(r, "dt_s") << ": measured " << measured
                                    << "%, predicted " << predicted << "%");
        CHECK(std::abs(measured - predicted) < 1.0);  // the tolerance, in points
        if (t.at(r, "scheme") == "euler") {
            CHECK(predicted > 2.0);  // the damping being measured is large...
            CHECK(std::abs(measured / predicted - 1) < 0.15);  // ...and measured to 15% of itself (worst 14% at 5e-4, vp)
        } else {
            CHECK(predicted < 0.05);  // BDF2: (omega dt)^3, far below what the envelope resolves
        }
    }
}

TEST_CASE("exercise 06: the displacement formulation locks at nu = 0.499, the velocity-pressure one does not", "[exercise]") {
    const std::string dir = runExercise("06-locking");
    const Table t = readTable(dir + "/locking.csv");
    std::map<std::string, double> ratio;
    for (size_t r = 0; r < t.rows.size(); ++r) ratio[t.at(r, "formulation") + " " + t.at(r, "nu")] = t.number(r, "ratio");
    INFO("displacement " << ratio["displacement 0.499"] << ", velocity-pressure " << ratio["velocity-pressure 0.499"]);
    CHECK(ratio["displacement 0.499"] < 0.5);                          // locked (measured 0.37)
    CHECK(std::abs(ratio["velocity-pressure 0.499"] - 1) < 0.03);     // beam theory (measured 1.007)
    CHECK(std::abs(ratio["displacement 0.3"] - 1) < 0.05);            // no locking at nu = 0.3 (measured 1.034)
}

TEST_CASE("exercise 08: the solid's pressure and the mean hoop stress against Lame", "[exercise]") {
    const std::string dir = runExercise("08-interface");
    const Table t = readTable(dir + "/interface.csv");
    REQUIRE(t.rows.size() == 6);  // 2 formulations x h/r_i = 0.05, 0.5, 2
    for (size_t r = 0; r < t.rows.size(); ++r) {
        INFO(t.at(r, "formulation") << ", h/r_i " << t.at(r, "h_over_ri"));
        // 8 radial cells: the cylinder study's mesh error at this resolution is a few 1e-3 to 2e-2 (thickest tube).
        CHECK(t.number(r, "ps_over_pfi") / t.number(r, "ps_over_pfi_exact") == Approx(1).epsilon(0.03));
        CHECK(t.number(r, "hoop_mean_over_thin_wall") == Approx(1).epsilon(0.03));
    }
}

TEST_CASE("exercise 02: the paper's predicted maxima are plane-strain values", "[exercise]") {
    const std::string dir = runExercise("02-plane");
    const Table t = readTable(dir + "/table2.csv");
    REQUIRE(t.rows.size() == 6);  // 3 beams x 2 planes
    for (size_t r = 0; r < t.rows.size(); ++r) {
        INFO(t.at(r, "beam") << ", plane " << t.at(r, "plane"));
        const double d = std::abs(t.number(r, "diff_pct")), df = std::abs(t.number(r, "freq_diff_pct"));
        if (t.at(r, "plane") == "strain") {
            CHECK(d < 5.0);   // measured 1.4-4.1% (the rest: 2 cells per metre, and 2 x static against a dynamic peak)
            CHECK(df < 2.0);  // measured 0.15-1.35%
        } else {
            CHECK(d > 9.0);   // plane stress misses by about nu^2 = 9% and more (measured 10.4-12.3%)
        }
    }
}

TEST_CASE("exercise 09: the front travels at sqrt((lambda + 2 mu)/rho) and smears with dx and the Courant number",
          "[exercise]") {
    const std::string dir = runExercise("09-waves");
    const Table t = readTable(dir + "/waves.csv");
    REQUIRE(t.rows.size() == 3);  // quick: 50 and 100 cells at C = 0.5, 100 cells at C = 4
    // E = 4e9, nu = 0.3, rho = 1450: lambda + 2 mu = E (1 - nu)/((1 + nu)(1 - 2 nu)).
    const double c = std::sqrt(4e9 * 0.7 / (1.3 * 0.4) / 1450);
    for (size_t r = 0; r < t.rows.size(); ++r) CHECK(t.number(r, "measured_speed_m_s") == Approx(c).epsilon(0.03));  // measured 0.8-2.2%
    CHECK(t.number(1, "front_width_m") < t.number(0, "front_width_m"));  // finer mesh, sharper front
    CHECK(t.number(2, "front_width_m") > 2 * t.number(1, "front_width_m"));  // C = 4 smears (measured 3.3x)
}

TEST_CASE("exercise 09, task 4 as the worksheet runs it (the top side free): the plate speed sqrt(E/(rho(1-nu^2))), not sqrt(E/rho)",
          "[exercise]") {
    const std::string dir =
        runExercise("09-waves", "--set boundaries.top.type=traction --set 'boundaries.top.traction=[0,0]'", "task4");
    const Table t = readTable(dir + "/waves.csv");
    REQUIRE(t.rows.size() == 3);
    const double plate = std::sqrt(4e9 / (1450 * (1 - 0.09))), bar = std::sqrt(4e9 / 1450), rollers = std::sqrt(4e9 * 0.7 / (1.3 * 0.4) / 1450);
    // The key's reference is the plate speed (1741 m/s): exact_5_s = 5 m / c.
    CHECK(t.number(0, "exact_5_s") == Approx(5 / plate).epsilon(1e-4));
    // The measured speeds: dispersed below the long-wave limit (the strip is 0.5 m wide), within 10% of it,
    // and far from the rollers' 1927 m/s.
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const double v = t.number(r, "measured_speed_m_s");
        INFO("run " << r << ": " << v << " m/s; plate " << plate << ", bar " << bar << ", rollers " << rollers);
        CHECK(std::abs(v / plate - 1) < 0.1);
        CHECK(v < 0.95 * rollers);
    }
}

TEST_CASE("exercise 07: both pressure conditions near the displacement formulation, traction balance nearer Hooke's law",
          "[exercise]") {
    const std::string dir = runExercise("07-pressure");
    const Table t = readTable(dir + "/pressure.csv");
    REQUIRE(t.rows.size() == 3);  // quick: the two conditions and the displacement formulation on 40x10
    const double nm = t.number(0, "tip_deflection_m"), tb = t.number(1, "tip_deflection_m"), d = t.number(2, "tip_deflection_m");
    CHECK(t.at(0, "case") == "normal-momentum");
    // The three formulations' tip deflections within the 40x10 mesh error (measured: -4.1%, -1.9%).
    CHECK(nm / d == Approx(1).epsilon(0.06));
    CHECK(tb / d == Approx(1).epsilon(0.06));
    // Pressures within 6% of the displacement formulation's max |p| (measured 2.6-5.2%), and the traction
    // balance's drift from Hooke's law below the normal momentum's (measured 0.11 against 0.34).
    for (size_t r = 0; r < 2; ++r) {
        CHECK(t.number(r, "boundary_p_diff_rel") < 0.06);
        CHECK(t.number(r, "interior_p_diff_rel") < 0.06);
    }
    CHECK(t.number(1, "pressure_drift_rel") < t.number(0, "pressure_drift_rel"));
    CHECK(std::filesystem::exists(dir + "/fig_pressure.png"));
}

TEST_CASE("exercise 05: the paper's 2x4 loops diverge at Courant number 3.9, the coupled solve stays bounded", "[exercise]") {
    const std::string dir = runExercise("05-stability");
    const Table t = readTable(dir + "/stability.csv");
    REQUIRE(t.rows.size() == 4);  // quick: dt = 1e-3, 3e-3 s, segregated and coupled
    for (size_t r = 0; r < t.rows.size(); ++r) {
        INFO("dt " << t.at(r, "dt_s") << ", " << t.at(r, "strategy"));
        if (t.at(r, "strategy") == "coupled") {
            CHECK(t.at(r, "diverged") == "no");
            // The coupled solve's maximum: twice the static deflection of the 40x10 mesh, 0.600-0.601 m at every dt.
            CHECK(t.number(r, "max_tip_m") == Approx(0.6).epsilon(0.01));
        } else {
            CHECK(t.at(r, "diverged") == "yes");  // measured: at steps 35 and 23
        }
    }
}

TEST_CASE("exercise 05, task 4 as the worksheet runs it (SET='piso.outer=20'): 20 outer loops hold Courant number 3.9",
          "[exercise]") {
    const std::string dir = runExercise("05-stability", "--set piso.outer=20", "task4");
    const Table t = readTable(dir + "/stability.csv");
    REQUIRE(t.rows.size() == 4);  // quick: dt = 1e-3 and 3e-3 s, segregated and coupled
    // The paper's 2x4 loops diverge at Courant number 3.85 (the test above); 20 outer loops stay bounded there
    // (the stability study's map: 2x20 bounded to Courant number 10 on 20x5) and the coupled solve at every step.
    CHECK(t.at(0, "strategy") == "segregated");
    CHECK(t.number(0, "courant") == Approx(3.85).epsilon(0.01));
    CHECK(t.at(0, "diverged") == "no");
    CHECK(t.at(1, "diverged") == "no");
    CHECK(t.at(3, "diverged") == "no");
    std::ifstream key(dir + "/answers.md");
    std::stringstream k;
    k << key.rdbuf();
    CHECK_THAT(k.str(), Contains("segregated 2x20"));
}

TEST_CASE("exercise 03: the free vibration's frequency equals the eigen-solve's and follows Timoshenko, not Euler-Bernoulli",
          "[exercise]") {
    const std::string dir = runExercise("03-vibration");
    const Table t = readTable(dir + "/frequency.csv");
    REQUIRE(t.rows.size() == 3);  // quick: L/h = 2, 10, 40
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const double L = t.number(r, "L_over_h");
        INFO("L/h " << L);
        // Time domain against the eigen-solve of the same system: 5 periods of a multi-mode signal (measured <= 0.31%).
        CHECK(t.number(r, "free_vibration_hz") == Approx(t.number(r, "eigen_hz")).epsilon(0.005));
        // Timoshenko within the mesh error of 8 cells through the height (measured -1.1 to -1.3%).
        CHECK(std::abs(t.number(r, "eigen_vs_timoshenko_pct")) < 2.0);
    }
    CHECK(t.number(0, "eigen_vs_eb_pct") < -10);  // L/h = 2: Euler-Bernoulli far too stiff (measured -15.7%)
    CHECK(std::abs(t.number(2, "eigen_vs_eb_pct")) < 2.0);  // L/h = 40: the theories agree
}

TEST_CASE("exercise 10: a run reaches the 1% budget, and the Pareto front is the runs no other run beats", "[exercise]") {
    const std::string dir = runExercise("10-budget");
    const Table t = readTable(dir + "/budget.csv");
    REQUIRE(t.rows.size() == 8);  // quick: 2 schemes x 50, 200 cells x Courant 0.5, 2
    bool underBudget = false;
    for (size_t r = 0; r < t.rows.size(); ++r) {
        underBudget = underBudget || t.number(r, "arrival_error_pct") < 1.0;
        // The front's definition, checked independently of the driver.
        bool dominated = false;
        for (size_t o = 0; o < t.rows.size(); ++o) {
            const double w = t.number(o, "wall_s"), e = t.number(o, "arrival_error_pct");
            const double wr = t.number(r, "wall_s"), er = t.number(r, "arrival_error_pct");
            dominated = dominated || (w <= wr && e < er) || (w < wr && e <= er);
        }
        CHECK((t.at(r, "pareto") == "yes") == !dominated);
    }
    CHECK(underBudget);  // measured: Euler on 200 cells at Courant 0.5, 0.25%
    // Refining at a fixed Courant number reduces the arrival error for both schemes (the smearing shrinks with dx).
    CHECK(t.number(2, "arrival_error_pct") < t.number(0, "arrival_error_pct"));  // euler 200 vs 50 cells, C = 0.5
    CHECK(t.number(6, "arrival_error_pct") < t.number(4, "arrival_error_pct"));  // bdf2
}

// Every other task with a variant of its own, run as the worksheet gives it
// (its SET as --set; the quick form), each against a formula computed here.
namespace {
// Eq. 19 (the paper's 2D cantilever): 4 tau L^3/(E h^2) [1 + 3/4 (1 + nu)(h/L)^2];
// plane strain with E' = E/(1 - nu^2), nu' = nu/(1 - nu).
double eq19(double tau, double L, double h, double E, double nu, bool strain) {
    if (strain) E /= 1 - nu * nu, nu /= 1 - nu;
    return 4 * tau * L * L * L / (E * h * h) * (1 + 0.75 * (1 + nu) * (h / L) * (h / L));
}
double richardsonOf(const Table& t, const char* column) {
    const double d1 = t.number(0, column), d2 = t.number(1, column), d3 = t.number(2, column);
    const double p = observedOrder(d2 - d1, d3 - d2);
    return d3 + (d3 - d2) / (std::pow(2.0, p) - 1);
}
}  // namespace

TEST_CASE("exercise 01, task 5 (SET='material.nu=0.45'): Richardson's value against Eq. 19 with nu = 0.45", "[exercise]") {
    const Table t = readTable(runExercise("01-cantilever", "--set material.nu=0.45", "task5") + "/deflection.csv");
    REQUIRE(t.rows.size() == 3);
    const double r = richardsonOf(t, "tip_deflection_m"), d = eq19(1e5, 10, 1, 4e9, 0.45, false);
    INFO("Richardson " << r << " m, Eq. 19 " << d << " m (nu = 0.3: " << eq19(1e5, 10, 1, 4e9, 0.3, false) << ")");
    // Only the shear term moves (by 3/4 (0.45 - 0.3) (h/L)^2 = 0.11%); the whole clamp stays
    // stiffer than Eq. 19's warping one (measured 0.67%, 0.43% at nu = 0.3).
    CHECK(r < d);
    CHECK(std::abs(r / d - 1) < 0.01);
}

TEST_CASE("exercise 02, task 3 (SET='mesh.ny=20'): the analytic columns do not move, the slender beam meets Eq. 19", "[exercise]") {
    const Table t = readTable(runExercise("02-plane", "--set mesh.ny=20", "task3") + "/table2.csv");
    REQUIRE(t.rows.size() == 6);
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const std::string beam = t.at(r, "beam");
        const double L = std::stod(beam.substr(0, beam.find('x')));
        const bool strain = t.at(r, "plane") == "strain";
        INFO(beam << ", plane " << t.at(r, "plane"));
        // The paper's beams: E 4 GPa, nu 0.3, h 5 m, end shear 1 MPa; 2 x Eq. 19 in the run's plane.
        CHECK(t.number(r, "eq19_this_plane_m") == Approx(2 * eq19(1e6, L, 5, 4e9, 0.3, strain)).epsilon(2e-3));
        // The slender beam at 4 cells a metre: 2 x static within 1% of 2 x Eq. 19 (measured +0.12% in plane strain).
        if (L == 40 && strain) CHECK(t.number(r, "twice_static_m") == Approx(t.number(r, "eq19_this_plane_m")).epsilon(0.01));
    }
}

TEST_CASE("exercise 03, task 4 (SET='mesh.ny=16'): the offset from Timoshenko falls by about 4, second order", "[exercise]") {
    const Table a = readTable(runExercise("03-vibration") + "/frequency.csv");
    const Table b = readTable(runExercise("03-vibration", "--set mesh.ny=16", "task4") + "/frequency.csv");
    REQUIRE(a.rows.size() == 3);
    REQUIRE(b.rows.size() == 3);
    for (size_t r = 1; r < 3; ++r) {  // L/h = 10 and 40 (at 2 the beam is no Timoshenko beam)
        const double o8 = a.number(r, "eigen_vs_timoshenko_pct"), o16 = b.number(r, "eigen_vs_timoshenko_pct");
        INFO("L/h " << a.at(r, "L_over_h") << ": offset " << o8 << "% on 8 cells through, " << o16 << "% on 16");
        CHECK(std::abs(o16) < 0.5);          // measured 0.34 and 0.39%
        CHECK(o8 / o16 > 3.0);               // second order: 4 (measured 3.8 and 3.2)
        CHECK(o8 / o16 < 5.0);
    }
}

TEST_CASE("exercise 04, task 4 (SET='time.end=1.5'): the loss per period does not depend on the run's length", "[exercise]") {
    const Table t = readTable(runExercise("04-damping", "--set time.end=1.5", "task4") + "/damping.csv");
    REQUIRE(t.rows.size() == 8);
    for (size_t r = 0; r < t.rows.size(); ++r) {
        // Euler's amplification per period, |lambda|^(steps a period): the roots of the oscillator's
        // characteristic equation are complex conjugates, so |lambda|^2 is their product:
        //   displacement, Euler twice: (lambda - 1)^2 = -w^2 lambda^2           -> |lambda|^2 = 1/(1 + w^2);
        //   velocity-pressure, D trapezoidal (Eq. 8): (lambda - 1)^2 = -w^2 lambda (lambda + 1)/2
        //                                                                      -> |lambda|^2 = 1/(1 + w^2/2).
        const double w = t.number(r, "omega_dt"), n = t.number(r, "steps_per_period");
        const double w2 = t.at(r, "formulation") == "displacement" ? w * w : 0.5 * w * w;
        const double predicted = 100 * (1 - std::pow(1 + w2, -0.5 * n));
        INFO(t.at(r, "formulation") << ", " << t.at(r, "scheme") << ", dt " << t.at(r, "dt_s") << ": measured "
                                    << t.number(r, "measured_loss_per_period_pct") << "%");
        if (t.at(r, "scheme") == "euler") {
            CHECK(t.number(r, "predicted_loss_per_period_pct") == Approx(predicted).epsilon(0.01));
            CHECK(std::abs(t.number(r, "measured_loss_per_period_pct") - predicted) < 1.0);  // measured at most 0.39 points
        } else {
            // BDF2's loss is below what five periods resolve: the measured floor is the envelope's (at most 1.9%).
            CHECK(std::abs(t.number(r, "measured_loss_per_period_pct")) < 2.5);
        }
    }
}

TEST_CASE("exercise 06, task 4 (SET='mesh.height=2'): beam theory for h = 2 m, the thicker beam locks less", "[exercise]") {
    const Table a = readTable(runExercise("06-locking") + "/locking.csv");
    const Table b = readTable(runExercise("06-locking", "--set mesh.height=2", "task4") + "/locking.csv");
    std::map<std::string, double> thin, thick;
    for (size_t r = 0; r < a.rows.size(); ++r) thin[a.at(r, "formulation") + " " + a.at(r, "nu")] = a.number(r, "ratio");
    for (size_t r = 0; r < b.rows.size(); ++r) {
        thick[b.at(r, "formulation") + " " + b.at(r, "nu")] = b.number(r, "ratio");
        CHECK(b.number(r, "beam_theory_m") == Approx(eq19(1e5, 10, 2, 4e9, b.number(r, "nu"), true)).epsilon(1e-3));
    }
    INFO("displacement at nu 0.499: h = 1 m " << thin["displacement 0.499"] << ", h = 2 m " << thick["displacement 0.499"]);
    CHECK(std::abs(thick["velocity-pressure 0.499"] - 1) < 0.03);  // measured 0.980
    CHECK(std::abs(thick["velocity-pressure 0.3"] - 1) < 0.03);    // measured 1.011
    CHECK(thick["displacement 0.499"] > thin["displacement 0.499"] + 0.2);  // measured 0.885 against 0.37
    CHECK(thick["displacement 0.499"] < thick["velocity-pressure 0.499"]);  // still locked, less
}

TEST_CASE("exercise 07, task 4 (SET='mesh.length=10 mesh.nx=20'): it runs, and the three formulations' tips agree", "[exercise]") {
    // Before, the tip probe stayed at x = 20 m, outside the shorter beam, and the worksheet added probes=[], on
    // which the exercise aborted.
    const Table t = readTable(runExercise("07-pressure", "--set mesh.length=10 --set mesh.nx=20", "task4") + "/pressure.csv");
    REQUIRE(t.rows.size() == 3);  // normal momentum, traction balance, displacement
    const double d = t.number(2, "tip_deflection_m");
    // A stubby beam (L/h = 2): Eq. 19 is only an estimate (measured 0.0451 against its 0.0489 m); the conditions
    // are consistent, so both velocity-pressure tips within 5% of the displacement formulation's (measured 4.1, 1.9%).
    CHECK(d == Approx(eq19(1e6, 10, 5, 4e9, 0.3, false)).epsilon(0.15));
    for (size_t r = 0; r < 2; ++r) CHECK(t.number(r, "tip_deflection_m") == Approx(d).epsilon(0.05));
}

TEST_CASE("exercise 08, task 4 (SET='material.nu=0.45'): p_s scales with (1 + nu) as Lame says", "[exercise]") {
    const Table a = readTable(runExercise("08-interface") + "/interface.csv");
    const Table b = readTable(runExercise("08-interface", "--set material.nu=0.45", "task4") + "/interface.csv");
    REQUIRE(b.rows.size() == 6);
    for (size_t r = 0; r < b.rows.size(); ++r) {
        const double h = b.number(r, "h_over_ri"), a2 = 1, b2 = (1 + h) * (1 + h);
        // Lame at the bore, plane strain: p_s = -(1 + nu)/3 (s_rr + s_tt) = -(1 + nu)/3 * 2 a^2 p_i/(b^2 - a^2), over p_i.
        const double exact = -(1 + 0.45) / 3 * 2 * a2 / (b2 - a2);
        INFO(b.at(r, "formulation") << ", h/r_i " << h << ": computed " << b.number(r, "ps_over_pfi") << ", exact " << exact);
        CHECK(b.number(r, "ps_over_pfi_exact") == Approx(exact).epsilon(1e-4));
        if (b.at(r, "formulation") == "velocity-pressure") {
            CHECK(b.number(r, "ps_over_pfi") == Approx(exact).epsilon(0.03));  // measured at most 2.7%
            // Against nu = 0.3: the factor (1.45/1.3) the formula has, to the mesh error.
            CHECK(b.number(r, "ps_over_pfi") / a.number(r, "ps_over_pfi") == Approx(1.45 / 1.3).epsilon(0.03));
        } else if (h < 0.1) {
            CHECK(b.number(r, "ps_over_pfi") == Approx(exact).epsilon(0.01));  // the thin tube: 0.02%
        }
    }
}
