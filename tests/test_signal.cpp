// Signal analysis on synthetic damped sinusoids with known frequency, mean
// and decay; and the measurement behind the choice of up-crossings over the
// FFT peak for the frequency.
#include "io/signal.hpp"
#include "catch.hpp"
#include <cmath>

using namespace unifsi;

namespace {
struct Synthetic {
    std::vector<double> t, x;
};
// x = m + A exp(-zeta w t) sin(w_d t + phase), sampled at dt
Synthetic damped(double f, double mean, double A, double zeta, double phase, double periods, double dt) {
    Synthetic s;
    double w = 2 * M_PI * f;
    for (double t = 0; t <= periods / f + 1e-12; t += dt) {
        s.t.push_back(t);
        s.x.push_back(mean + A * std::exp(-zeta * w * t) * std::sin(w * std::sqrt(1 - zeta * zeta) * t + phase));
    }
    return s;
}
}  // namespace

TEST_CASE("frequency and mean of an undamped sinusoid over a few periods", "[signal]") {
    // The step response of the beam: x = delta (1 - cos wt), starting at rest.
    Synthetic s = damped(3.35, 0.34, -0.34, 0.0, M_PI / 2, 3.2, 1e-3);
    SignalStats st = analyseSignal(s.t, s.x);
    CHECK(st.frequency == Approx(3.35).epsilon(1e-5));
    CHECK(st.mean == Approx(0.34).epsilon(1e-4));
    CHECK(st.max == Approx(0.68).epsilon(1e-4));
    CHECK(st.min == Approx(0.0).margin(1e-12));
    CHECK(st.periods == 2);
}

TEST_CASE("up-crossings beat the FFT peak on a few periods (the measured choice)", "[signal]") {
    for (double periods : {3.0, 5.0, 10.0}) {
        Synthetic s = damped(3.32, 0.31, 0.3, 0.002, 0.3, periods, 1e-3);
        double fz = analyseSignal(s.t, s.x).frequency;
        double ff = fftFrequency(s.t, s.x);
        double ez = std::abs(fz / (3.32 * std::sqrt(1 - 0.002 * 0.002)) - 1), ef = std::abs(ff / 3.32 - 1);
        INFO(periods << " periods: up-crossing error " << ez << ", FFT error " << ef);
        CHECK(ez < 1e-4);
        CHECK(ez < ef);
        CHECK(ef < 0.05);  // the FFT estimate is still in the right place
    }
}

TEST_CASE("the envelope recovers the decay rate of a damped sinusoid", "[signal]") {
    const double f = 2.0, zeta = 0.01, mean = 1.0;
    Synthetic s = damped(f, mean, 0.5, zeta, 0.0, 20, 1e-3);
    Envelope e = envelope(s.t, s.x, analyseSignal(s.t, s.x).mean);
    REQUIRE(e.peak.size() >= 15);
    // log(peak - mean) falls at zeta * omega per second
    double rate = std::log((e.peak.front() - mean) / (e.peak.back() - mean)) / (e.t.back() - e.t.front());
    CHECK(rate == Approx(zeta * 2 * M_PI * f).epsilon(0.01));
}

TEST_CASE("a signal without two up-crossings has no frequency", "[signal]") {
    std::vector<double> t{0, 1, 2, 3}, x{0, 1, 2, 3};
    SignalStats st = analyseSignal(t, x);
    CHECK(std::isnan(st.frequency));
    CHECK(st.mean == Approx(1.5));
    CHECK(st.periods == 0);
}
