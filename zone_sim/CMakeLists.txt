# The step loop every simulation runs (the seasons and the toy zone).
add_library(plugtherm_season_loop STATIC experiment/season_loop.cc)
target_link_libraries(plugtherm_season_loop PUBLIC plugtherm_core)

add_library(plugtherm_toy STATIC toy/toy_zone.cc toy/toy_experiment.cc)
target_link_libraries(plugtherm_toy PUBLIC plugtherm_core plugtherm_season_loop)

add_library(plugtherm_sim STATIC
  weather/epw.cc
  weather/summer_months.cc
  weather/weather_series.cc
  solar/solar.cc
  building/building_spec.cc
  thermal/iso13790_zone.cc
  zone/drivers.cc
  zone/zone.cc
  experiment/bestest.cc
  experiment/season_run.cc
  experiment/mode_check.cc
  experiment/report.cc
  experiment/table1.cc
  experiment/table1_report.cc
  experiment/objective.cc
  experiment/compare.cc
  experiment/run_summary.cc
  experiment/table1_record.cc
  experiment/compare_report.cc
  controllers/controller_factory.cc
  controllers/nfq_zone_controller.cc
  controllers/oracle_controller.cc
  occupants/occupant.cc
)
find_package(Threads REQUIRED)
# The physics, the controllers and the in-process runs: no Fast DDS (nor MQTT) here.
target_link_libraries(plugtherm_sim PUBLIC plugtherm_core plugtherm_season_loop PkgConfig::TOMLPP Threads::Threads)

# The layer above: the same runs with an edge agent per zone over DDS (run --distributed).
add_library(plugtherm_sim_distributed STATIC
  distributed/agent_controller_keys.cc
  distributed/child_process.cc
  distributed/cosim_link.cc
  distributed/remote_zone_controller.cc
  distributed/distributed_run.cc
)
target_link_libraries(plugtherm_sim_distributed PUBLIC plugtherm_sim plugtherm_dds plugtherm_mqtt)

# Sweeps on a cluster: a comparison's runs as one Slurm job array (compare --slurm).
add_library(plugtherm_sim_cluster STATIC cluster/slurm_runner.cc)
target_link_libraries(plugtherm_sim_cluster PUBLIC plugtherm_core)
target_include_directories(plugtherm_sim_cluster PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(plugtherm-sim
  cli/main.cc
  cli/data_paths.cc
  cli/pmv_command.cc
  cli/learn_demo_command.cc
  cli/bestest_command.cc
  cli/scenario_inputs.cc
  cli/run_command.cc
  cli/table1_command.cc
  cli/gnuplot.cc
  cli/compare_command.cc
  cli/runs_on_slurm.cc
)
target_compile_definitions(plugtherm-sim PRIVATE PLUGTHERM_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(plugtherm-sim PRIVATE plugtherm_sim_distributed plugtherm_sim_cluster plugtherm_toy CLI11::CLI11)
