// Steady-state check of one Gamma point (notes section 5: tapped monodisperse
// disks order slowly, so phi may still drift after the discarded taps).
//
// From the recorded taps' phi series: mean, standard deviation, integrated
// autocorrelation time tau (taps, summed until the autocorrelation first turns
// negative), standard error sqrt(2 tau var / n) that accounts for correlated
// taps, the means of `blocks` consecutive blocks, and the drift between the
// first and last block in units of its standard error (tau of the detrended
// series, so a smooth trend cannot hide in a long tau), and the least-squares
// slope of the series against tap number with its standard error (residual
// variance, inflated by the residuals' own autocorrelation time).
// steady = |drift_sigma| < max_sigma and |slope_sigma| < max_sigma (3 by default).
#pragma once

#include <vector>

namespace arches {

struct SteadyStateReport {
    int n = 0;                     ///< samples
    double mean = 0.0, std_dev = 0.0;
    double tau = 0.5;              ///< integrated autocorrelation time [taps], 0.5 = uncorrelated
    double std_error = 0.0;        ///< of the mean, correlation-corrected
    std::vector<double> block_means;
    double drift_sigma = 0.0;      ///< (last block - first block) / its standard error [-]
    double slope = 0.0;            ///< d(series)/d(tap) [per tap]
    double slope_sigma = 0.0;      ///< slope / its standard error [-]
    bool steady = false;
};

SteadyStateReport steady_state_report(const std::vector<double>& series, int blocks = 4, double max_sigma = 3.0);

}  // namespace arches
