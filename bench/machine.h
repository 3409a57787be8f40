// What a benchmark reports about the run besides its timings: the machine (these
// are shared and loaded, so the load average goes with every table) and the median
// of repeats.
#pragma once

#include <string>
#include <vector>

namespace arches::bench {

/// The CPU's model name from /proc/cpuinfo ("unknown" if absent).
std::string cpu_model();
/// The three load averages of /proc/loadavg.
std::string load_average();
/// The median of the values (0 for none).
double median(std::vector<double> values);

}  // namespace arches::bench
