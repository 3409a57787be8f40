# io: scenario files, JSON object files, checkpoints and atomic writes, configuration frames, LAMMPS data,
# the external start read, the per-point run outputs, the run lock, the analysis files.
arches_module(io SOURCES
  analysis_files.cpp
  checkpoint.cpp
  configuration_frames.cpp
  json_file.cpp
  lammps_data.cpp
  run_lock.cpp
  run_outputs.cpp
  scenario.cpp
  scenario_json.cpp
  scenario_keys.cpp
  scenario_schema.cpp
  start_configuration.cpp)
