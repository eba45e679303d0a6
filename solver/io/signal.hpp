// Analysis of a probe's time series (used by the summary and every study):
// mean, extremes, dominant frequency, and the envelope (the peak of each
// period).  Frequency by up-crossings of the fluctuation about the mean,
// linearly interpolated -- on a few periods it is far more accurate than the
// FFT peak (see tests/test_signal.cpp, which measures both).
#pragma once
#include <vector>

namespace unifsi {

struct SignalStats {
    double min = 0, max = 0;
    double mean = 0;       // over whole periods when there are two up-crossings or more
    double frequency = 0;  // Hz; NaN when fewer than two up-crossings
    int periods = 0;       // whole periods found
};

struct Envelope {
    std::vector<double> t, peak;  // the maximum of each period, parabola-refined
};

SignalStats analyseSignal(const std::vector<double>& t, const std::vector<double>& x);
// Times of the up-crossings of x through `level`, linearly interpolated.
std::vector<double> upCrossings(const std::vector<double>& t, const std::vector<double>& x, double level);
Envelope envelope(const std::vector<double>& t, const std::vector<double>& x, double level);
// The FFT alternative (GSL, Hann window, zero padding, parabolic peak), kept
// for the comparison; expects uniform sampling.
double fftFrequency(const std::vector<double>& t, const std::vector<double>& x);

}  // namespace unifsi
