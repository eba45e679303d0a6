// `unifsi plot`: pictures of a finished run with gnuplot -- the deformed mesh
// coloured by a field, the probe time series with their analytic references,
// an animated GIF of the deformed shape -- read from the run's directory
// (summary.json, probes.csv, fields.pvd and its .vts frames).
//
// Also the one reader of a run's probes.csv, which the studies share.
// Not part of what computes a run: the studies' cache key leaves it out.
#pragma once
#include <string>
#include <vector>

namespace unifsi {

struct PlotOptions {
    std::vector<std::string> runs;  // one: its figure; several: side by side, one colour scale
    std::string kind = "all";       // field | probes | animation | all
    std::string field = "vonmises";
    std::string format = "png";     // png | svg (animations are GIF)
    std::string out;                // file (one figure) or directory (all); default RUN/plots/
    std::vector<std::string> labels;  // panel titles for several runs
    double scale = -1;              // displacement magnification; < 0: automatic
    // The frame nearest this time (one for all runs, or one per run); none: the last.
    std::vector<double> times;
    int maxFrames = 150;            // animation: at most this many frames (evenly picked)
    bool difference = false;        // two runs on one mesh: a third panel, the second minus the first
    bool quiet = false;
};

// Makes the figures; returns the files written.  InputError for bad options
// or a directory that is not a finished run; IoError if gnuplot fails or a
// file cannot be written.
std::vector<std::string> plotRuns(const PlotOptions& options);

// A run's probes.csv: the column names after t, and each row (t first).
// Strict: every row holds a number for every column and time does not run
// back; a torn or edited file is an InputError naming the file and the line.
struct ProbeTable {
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;
};
ProbeTable readProbesCsv(const std::string& path);

}  // namespace unifsi
