# stats: summaries of tap series (autocorrelation-corrected errors, bounded series),
# pooling over replicas, split-R-hat, the normal distribution, the steady-state test, the
# convergence rules of a point.
arches_module(stats SOURCES
  bounded_series.cpp
  convergence.cpp
  normal_distribution.cpp
  replica_statistics.cpp
  split_rhat.cpp
  steady_state.cpp
  student_t.cpp
  tap_series.cpp)
target_link_libraries(arches_stats PUBLIC nlohmann_json::nlohmann_json)
