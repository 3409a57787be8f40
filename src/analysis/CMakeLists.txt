# analysis: supports, arches, force statistics, binned samples, tail fits, the per-point
# and per-run analysis, and the analysis document (analysis.json and the figure tables) as data.
arches_module(analysis SOURCES
  analysis_report.cpp
  arch_finder.cpp
  binned_samples.cpp
  force_statistics.cpp
  gamma_min.cpp
  point_analysis.cpp
  run_analysis.cpp
  supports.cpp
  tail_fit.cpp)
