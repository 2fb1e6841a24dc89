add_library(plugtherm_core STATIC
  util/status.cc
  util/clock.cc
  util/console.cc
  util/state_record.cc
  util/range_check.cc
  util/zone_id.cc
  util/fault_points.cc
  util/atomic_file.cc
  comfort/pmv.cc
  tariff/tariff.cc
  learning/mlp.cc
  learning/mlp_gradient_pass.cc
  learning/rprop.cc
  learning/running_scaler.cc
  learning/exploration.cc
  learning/q_model.cc
  learning/q_model_codec.cc
  learning/bellman_target.cc
  learning/nfq_trainer.cc
  control/decision_cycle.cc
  control/action_selector.cc
  control/response_model.cc
  control/manual_hold.cc
  control/warm_up.cc
  control/reversal_hold.cc
  control/changeover.cc
  control/week_schedule.cc
  control/occupant_preference.cc
  control/setpoint_source.cc
  control/reading_rules.cc
  control/features.cc
  control/retrainer.cc
  control/controller_config.cc
  control/controller_config_keys.cc
  control/learning_digest.cc
  storage/transitions_book.cc
  storage/model_registry.cc
  storage/sqlite_db.cc
)
find_package(ZLIB REQUIRED)
target_include_directories(plugtherm_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plugtherm_core PUBLIC Eigen3::Eigen fmt::fmt SQLite::SQLite3 PkgConfig::TOMLPP PRIVATE ZLIB::ZLIB)
# Eigen's own vectorisation only: no -march flags, so the same code builds for ARMv6.
target_compile_definitions(plugtherm_core PUBLIC EIGEN_MPL2_ONLY)
# The one exception, on x86-64 hosts: the gradient pass again, built for AVX2 and chosen at run
# time where the processor has it (learning/mlp_gradient_pass.h); it gives the portable pass's bits.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  target_sources(plugtherm_core PRIVATE learning/mlp_gradient_pass_avx2.cc)
  set(avx2_pass_options -mavx2 -mno-fma)
  # GCC reorders instructions before register allocation only when asked: this file's tanh loop
  # (four independent packets at a time) needs their long dependency chains interleaved. Only the
  # order of independent instructions changes, never an operation.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND avx2_pass_options -fschedule-insns -fsched-pressure)
  endif()
  set_source_files_properties(learning/mlp_gradient_pass_avx2.cc PROPERTIES COMPILE_OPTIONS "${avx2_pass_options}")
  set_source_files_properties(learning/mlp_gradient_pass.cc PROPERTIES COMPILE_DEFINITIONS PLUGTHERM_AVX2_PASS)
endif()

add_subdirectory(dds)
