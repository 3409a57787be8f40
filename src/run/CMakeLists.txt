# run: the sweep (workers, checkpoints, resume, summary.json), chain and point results,
# merging shards, the analysis of a run directory.
arches_module(run SOURCES
  merged_analysis.cpp
  physics_fingerprint.cpp
  point_result.cpp
  run_directory_analysis.cpp
  run_extension.cpp
  run_merge.cpp
  run_progress.cpp
  sweep.cpp)
