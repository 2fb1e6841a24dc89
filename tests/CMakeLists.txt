include(GoogleTest)
set(PLUGTHERM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder beside the project")

add_executable(plugtherm-unit-tests
  ../core/comfort/pmv_test.cc
  ../core/tariff/tariff_test.cc
  ../core/learning/mlp_test.cc
  ../core/learning/rprop_test.cc
  ../core/learning/running_scaler_test.cc
  ../core/learning/exploration_test.cc
  ../core/learning/q_model_test.cc
  ../core/learning/q_model_codec_test.cc
  ../core/learning/bellman_target_test.cc
  ../core/learning/nfq_trainer_test.cc
  ../core/control/rules_test.cc
  ../core/control/retrainer_test.cc
  ../core/control/decision_cycle_test.cc
  ../core/control/occupant_preference_test.cc
  ../core/control/week_schedule_test.cc
  ../core/control/warm_up_test.cc
  ../core/control/reversal_hold_test.cc
  ../core/control/changeover_test.cc
  ../core/control/action_selector_test.cc
  ../core/control/response_model_test.cc
  ../core/control/nfq_rules_test.cc
  ../core/control/controller_config_keys_test.cc
  ../core/control/learning_digest_test.cc
  ../core/storage/transitions_book_test.cc
  ../core/storage/model_registry_test.cc
  ../core/util/clock_test.cc
  ../core/util/state_record_test.cc
  ../core/util/zone_id_test.cc
  ../core/util/atomic_file_test.cc
  learning/controller_learns_test.cc
  ../core/util/fault_points_test.cc
)
target_link_libraries(plugtherm-unit-tests PRIVATE plugtherm_toy GTest::gtest_main)
target_compile_definitions(plugtherm-unit-tests PRIVATE
  PLUGTHERM_ISO7730_TABLE="${PROJECT_SOURCE_DIR}/core/comfort/testdata/iso7730_tableD1.json"
  PLUGTHERM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(plugtherm-unit-tests DISCOVERY_TIMEOUT 60)

add_executable(plugtherm-sim-tests
  ../zone_sim/weather/epw_test.cc
  ../zone_sim/weather/summer_months_test.cc
  ../zone_sim/solar/solar_test.cc
  ../zone_sim/thermal/iso13790_zone_test.cc
  ../zone_sim/building/building_spec_test.cc
  ../zone_sim/zone/zone_test.cc
  ../zone_sim/experiment/bestest_test.cc
  ../zone_sim/experiment/season_run_test.cc
  ../zone_sim/experiment/mode_check_test.cc
  ../zone_sim/experiment/report_test.cc
  ../zone_sim/experiment/compare_report_test.cc
  ../zone_sim/experiment/compare_test.cc
  ../zone_sim/experiment/run_summary_test.cc
  ../zone_sim/experiment/table1_test.cc
  ../zone_sim/experiment/table1_record_test.cc
)
# The physics and the in-process runs build and test without Fast DDS: plugtherm_sim alone.
target_link_libraries(plugtherm-sim-tests PRIVATE plugtherm_sim GTest::gtest_main)
target_compile_definitions(plugtherm-sim-tests PRIVATE PLUGTHERM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/zone_sim/data")
gtest_discover_tests(plugtherm-sim-tests DISCOVERY_TIMEOUT 60)
add_executable(plugtherm-trainer-tests ../trainer_service/zone_assignment_test.cc)
target_link_libraries(plugtherm-trainer-tests PRIVATE plugtherm_trainer GTest::gtest_main)
gtest_discover_tests(plugtherm-trainer-tests DISCOVERY_TIMEOUT 60)
add_executable(plugtherm-sim-distributed-tests ../zone_sim/distributed/child_process_test.cc
  ../zone_sim/distributed/agent_controller_keys_test.cc)
target_link_libraries(plugtherm-sim-distributed-tests PRIVATE plugtherm_sim_distributed GTest::gtest_main)
gtest_discover_tests(plugtherm-sim-distributed-tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli.pmv_json COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/pmv_cli_test.cmake)

if(PLUGTHERM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(plugtherm-bench bench/learning_bench.cc bench/simulator_bench.cc bench/dds_bench.cc)
  target_compile_definitions(plugtherm-bench PRIVATE PLUGTHERM_EDGE_BIN="$<TARGET_FILE:plugtherm-edge>"
    PLUGTHERM_MAKE_PKI="${PROJECT_SOURCE_DIR}/deploy/security/make-pki.sh")
  add_dependencies(plugtherm-bench plugtherm-edge plugtherm-trainer)
  target_link_libraries(plugtherm-bench PRIVATE plugtherm_toy plugtherm_sim_distributed benchmark::benchmark)
  target_compile_definitions(plugtherm-bench PRIVATE PLUGTHERM_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/zone_sim/data")
  # FANN (libfann-dev, scripts/setup.sh) beside our retrain, as the reference; host only.
  find_library(FLOATFANN_LIBRARY floatfann)
  find_path(FANN_INCLUDE_DIR floatfann.h)
  if(FLOATFANN_LIBRARY AND FANN_INCLUDE_DIR)
    target_sources(plugtherm-bench PRIVATE bench/fann_bench.cc)
    target_include_directories(plugtherm-bench PRIVATE ${FANN_INCLUDE_DIR})
    target_link_libraries(plugtherm-bench PRIVATE ${FLOATFANN_LIBRARY})
  else()
    message(STATUS "libfann-dev not found: plugtherm-bench runs without BM_FannRetrain")
  endif()
  # The learning benchmarks alone (core only, no simulator, no DDS): what the Pi build measures.
  add_executable(plugtherm-learning-bench bench/learning_bench.cc)
  target_link_libraries(plugtherm-learning-bench PRIVATE plugtherm_core benchmark::benchmark)
endif()

add_test(NAME cli.sim_commands COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -DDATA=${PROJECT_SOURCE_DIR}/zone_sim/data
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_out -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_cli_test.cmake)

# Integration: real processes over DDS on loopback, each test on its own domain: the one rule
# for them (100..232, one test source each, never the 1..99 a run without --domain draws from
# its pid) is checked over every test source.
add_test(NAME meta.test_domains COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/meta/test_domains.sh ${PROJECT_SOURCE_DIR})
set(SIM_DATA ${PROJECT_SOURCE_DIR}/zone_sim/data)
# Past the rule's two days, so that the learnt response model decides (MODEL_DECIDES); the agents
# warm the rooms up two hours before occupancy as the in-process controllers do.
add_test(NAME integration.lockstep_equality COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -DDATA=${SIM_DATA} -DDOMAIN=171 -DDAYS=4 "-DCONTROLLER_TOML=prior_days = 2|precondition_hours = 2" -DMODEL_DECIDES=1
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/it_equality -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/lockstep_equality.cmake)
# A non-default network: the trainer must read it from --controller-config too, or it refuses.
# With a one-day prior, nfq-network's network decides from the second day (NETWORK_DECIDES).
add_test(NAME integration.lockstep_network COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -DDATA=${SIM_DATA} -DDOMAIN=177 -DDAYS=3 -DCONTROLLER=nfq-network -DNETWORK_DECIDES=1
  "-DCONTROLLER_TOML=hidden_units = [6, 6]|prior_days = 1"
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/it_network -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/lockstep_equality.cmake)
# The paper's controller, distributed, is the in-process one too.
add_test(NAME integration.lockstep_paper COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -DDATA=${SIM_DATA} -DDOMAIN=178 -DDAYS=2 -DCONTROLLER=nfq-paper
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/it_paper -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/lockstep_equality.cmake)
# A heat pump that heats and cools (BESTEST 900's ideal system) cools on sunny Athens winter
# noons: the agents hear which way it ran (ZoneState.hvac_running) as the in-process controller
# does, and their rule's cheap side follows it (without it: 51.2 kWh distributed, 28.8 in-process).
add_test(NAME integration.lockstep_both_ways COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -DDATA=${SIM_DATA} -DDOMAIN=179 -DDAYS=3 -DBUILDING=bestest900 -DSEASON=winter -DTRADEOFF=1
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/it_both_ways -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/lockstep_equality.cmake)
# Three trainers split eight zones by the stated rule (trainer_service/zone_assignment.h): each
# serves, no zone from two, and the result is the one trainer's and the in-process run's.
add_test(NAME integration.lockstep_trainers COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -DDATA=${SIM_DATA} -DDOMAIN=151 -DDAYS=3 -DZONES=8 -DTRAINERS=3
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/it_trainers -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/lockstep_equality.cmake)
# With DDS-Security: encryption and access control change no result (DDS domain 206).
add_test(NAME integration.lockstep_security COMMAND ${CMAKE_COMMAND}
  -DSIM=$<TARGET_FILE:plugtherm-sim> -DDATA=${SIM_DATA} -DDOMAIN=206 -DDAYS=2 -DMAKE_PKI=${PROJECT_SOURCE_DIR}/deploy/security/make-pki.sh
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/it_security -P ${CMAKE_CURRENT_SOURCE_DIR}/integration/lockstep_equality.cmake)
add_test(NAME integration.trainer_kill COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/process_kill.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_trainer_kill 172 trainer)
add_test(NAME integration.agent_kill COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/process_kill.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_agent_kill 173 agent)

# kill -9 of the agents at seeded points (book write, retrain, before the set-point) and at random
# moments: KPIs and books equal the uninterrupted run's. The seed of the points is printed.
add_test(NAME integration.crash_consistency COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/crash_consistency.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_crash 181 20261216)
add_test(NAME integration.state_dir_reuse COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/state_dir_reuse.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_state_dir 191)
set_tests_properties(integration.crash_consistency integration.state_dir_reuse PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
# kill -9 of the simulator and --resume at once, while its agents are still stopping.
add_test(NAME integration.sim_resume_at_once COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sim_resume_at_once.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_sim_resume 193)
set_tests_properties(integration.sim_resume_at_once PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
# The fault campaign (scripts/fault-campaign.sh): kill -9 of any process of a distributed run at
# 20 seeded points, storage faults and bad values; prints its table of figures. Bounded to
# about 3 minutes; PLUGTHERM_FAULT_* make it longer.
add_test(NAME integration.fault_campaign COMMAND ${PROJECT_SOURCE_DIR}/scripts/fault-campaign.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_fault_campaign 192)
set_tests_properties(integration.fault_campaign PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)

add_executable(plugtherm-integration-tests integration/model_rejection_test.cc integration/received_values_test.cc
  ../core/dds/dds_node_test.cc)
target_link_libraries(plugtherm-integration-tests PRIVATE plugtherm_sim_distributed GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(plugtherm-integration-tests PRIVATE PLUGTHERM_EDGE_BIN="$<TARGET_FILE:plugtherm-edge>"
  PLUGTHERM_TRAINER_BIN="$<TARGET_FILE:plugtherm-trainer>")
add_dependencies(plugtherm-integration-tests plugtherm-edge plugtherm-trainer)
gtest_discover_tests(plugtherm-integration-tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)

# DDS-Security with make-pki.sh's files (DDS domains 202..205).
add_executable(plugtherm-security-tests security/security_test.cc)
target_link_libraries(plugtherm-security-tests PRIVATE plugtherm_dds GTest::gtest_main)
target_compile_definitions(plugtherm-security-tests PRIVATE PLUGTHERM_MAKE_PKI="${PROJECT_SOURCE_DIR}/deploy/security/make-pki.sh"
  PLUGTHERM_BAD_IDENTITIES="${CMAKE_CURRENT_SOURCE_DIR}/security/bad_identities.sh")
gtest_discover_tests(plugtherm-security-tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)

# The halves of armel.crossarch, built for both architectures (scripts/build-pi.sh builds it too).
add_executable(plugtherm-crossarch crossarch/crossarch_tool.cc)
target_link_libraries(plugtherm-crossarch PRIVATE plugtherm_core)

add_executable(plugtherm-edge-tests ../edge_agent/agent_config_test.cc ../edge_agent/sources/reading_set_test.cc ../edge_agent/sources/running_state_test.cc ../edge_agent/sources/presence_test.cc ../edge_agent/sources/price_test.cc
  ../edge_agent/outputs/setpoint_sink_test.cc ../edge_agent/home_assistant/commands_test.cc
  ../edge_agent/home_assistant/user_settings_test.cc ../edge_agent/changeover_store_test.cc ../edge_agent/home_assistant/hvac_action_test.cc ../edge_agent/safety/safety_guard_test.cc ../core/dds/conversions_test.cc ../core/dds/topics_test.cc
  ../core/dds/qos_presets_test.cc)
target_link_libraries(plugtherm-edge-tests PRIVATE plugtherm_edge GTest::gtest_main)
target_compile_definitions(plugtherm-edge-tests PRIVATE PLUGTHERM_EDGE_EXAMPLE="${PROJECT_SOURCE_DIR}/deploy/config/edge.example.toml"
  PLUGTHERM_EDGE_HOME_EXAMPLE="${PROJECT_SOURCE_DIR}/deploy/config/edge.home.example.toml")
gtest_discover_tests(plugtherm-edge-tests DISCOVERY_TIMEOUT 60)
# The agent in-process on a wall clock the test moves (AgentEnv), over DDS domain 210.
add_executable(plugtherm-agent-tests ../edge_agent/edge_agent_test.cc)
target_link_libraries(plugtherm-agent-tests PRIVATE plugtherm_edge GTest::gtest_main)
gtest_discover_tests(plugtherm-agent-tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
# The agent in a home: a real mosquitto broker and a fake IIO tree (DDS domain 184); the
# simulator as the house over MQTT (plugtherm-sim run --mqtt, DDS domain 185).
add_executable(plugtherm-home-tests integration/home_mqtt_test.cc integration/mqtt_house_test.cc integration/mqtt_tls_test.cc)
target_include_directories(plugtherm-home-tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(plugtherm-home-tests PRIVATE plugtherm_edge plugtherm_sim_distributed GTest::gtest_main)
target_compile_definitions(plugtherm-home-tests PRIVATE PLUGTHERM_EDGE_BIN="$<TARGET_FILE:plugtherm-edge>"
  PLUGTHERM_SIM_BIN="$<TARGET_FILE:plugtherm-sim>" PLUGTHERM_SIM_DATA="${PROJECT_SOURCE_DIR}/zone_sim/data"
  PLUGTHERM_DASH_BIN="$<TARGET_FILE:plugtherm-dash>")
add_dependencies(plugtherm-home-tests plugtherm-edge plugtherm-sim plugtherm-trainer plugtherm-dash)
gtest_discover_tests(plugtherm-home-tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
set_tests_properties(integration.lockstep_equality integration.lockstep_trainers integration.lockstep_network integration.lockstep_paper integration.lockstep_security integration.lockstep_both_ways integration.trainer_kill integration.agent_kill
  PROPERTIES RUN_SERIAL TRUE)
# zone0's agent killed three times: each time the restarted agent answers before the simulator
# gives the step up (its set-point timeout). Over shared memory only (shm_only.xml) it does not
# always: Fast DDS 2.9's surviving writers keep filling the port segment of the dead participant,
# whose id and port the restarted one takes over (README, Transport); disabled until that holds.
foreach(kill_case "agent_kill_repeated default" "shm_agent_kill ${CMAKE_CURRENT_SOURCE_DIR}/integration/shm_only.xml")
  string(REPLACE " " ";" kill_args "${kill_case}")
  list(GET kill_args 0 kill_name)
  list(GET kill_args 1 kill_profile)
  add_test(NAME integration.${kill_name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/repeated_kill.sh
    $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_${kill_name} 208 3 ${kill_profile})
  set_tests_properties(integration.${kill_name} PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(integration.shm_agent_kill PROPERTIES DISABLED TRUE)
# Sweeps on a cluster: compare's and table1's runs as a Slurm job array on a single-node Slurm of this machine.
add_test(NAME slurm.compare_equals_in_process COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/compare_on_slurm.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_slurm_compare)
set_tests_properties(slurm.compare_equals_in_process PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
add_test(NAME slurm.table1_equals_in_process COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/table1_on_slurm.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_slurm_table1)
set_tests_properties(slurm.table1_equals_in_process PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
add_test(NAME integration.dashboard COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/dashboard.sh
  $<TARGET_FILE:plugtherm-sim> $<TARGET_FILE:plugtherm-dash> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_dashboard 175)
set_tests_properties(integration.dashboard PROPERTIES RUN_SERIAL TRUE)
# Storage faults: damaged, foreign and read-only books; a full disk and full standard streams.
add_test(NAME integration.corrupt_book COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/corrupt_book.sh
  $<TARGET_FILE:plugtherm-sim> $<TARGET_FILE:plugtherm-dash> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_corrupt_book 182)
add_test(NAME integration.disk_full COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/disk_full.sh
  $<TARGET_FILE:plugtherm-sim> $<TARGET_FILE:plugtherm-dash> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_disk_full 182)
set_tests_properties(integration.corrupt_book integration.disk_full PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
set_tests_properties(integration.disk_full PROPERTIES SKIP_RETURN_CODE 77)

# A LAN of network namespaces (root; skipped otherwise): the deploy/dds profiles as shipped, with
# the hosts' addresses put in, and one fault each; books exact after the heal.
set(LAN_SH ${CMAKE_CURRENT_SOURCE_DIR}/lan/netns_lan.sh)
foreach(lan_case "lan none 194" "discovery_client partition 195" "lan partition 194" "lan trainer-restart 194"
                 "lan trainer-wipe 194" "lan flap 194"
                 "lan flap-trainer 194" "lan loss 194")
  string(REPLACE " " ";" lan_args "${lan_case}")
  list(GET lan_args 0 lan_profile)
  list(GET lan_args 1 lan_fault)
  list(GET lan_args 2 lan_domain)
  set(lan_name lan.${lan_profile}.${lan_fault})
  add_test(NAME ${lan_name} COMMAND ${LAN_SH} $<TARGET_FILE:plugtherm-sim> ${SIM_DATA}
    ${CMAKE_CURRENT_BINARY_DIR}/it_${lan_profile}_${lan_fault} ${lan_domain} ${lan_profile} ${lan_fault})
  set_tests_properties(${lan_name} PROPERTIES RUN_SERIAL TRUE TIMEOUT 180 SKIP_RETURN_CODE 77)
endforeach()
# Short enough for ctest: zone1 down 12 s (beyond the 10 s lease) every 15 s; one day at 30 % loss.
# A wiped book takes the trainer about 7 s to refill, so that run goes on to a retrain after it.
set_tests_properties(lan.lan.trainer-wipe PROPERTIES ENVIRONMENT "LAN_DAYS=9")
# The day-long cut begins where the run has got to (noon of day 3 or a little after) and may heal
# just before day 5's first retrain: a seventh day gives the resynchronised agents one more.
set_tests_properties(lan.lan.partition lan.discovery_client.partition PROPERTIES ENVIRONMENT "LAN_DAYS=7")
set_tests_properties(lan.lan.flap PROPERTIES ENVIRONMENT "LAN_DAYS=10;FLAP_PERIOD=15;FLAP_DOWN=12")
set_tests_properties(lan.lan.flap-trainer PROPERTIES ENVIRONMENT "LAN_DAYS=30;FLAP_PERIOD=15;FLAP_DOWN=12")
set_tests_properties(lan.lan.loss PROPERTIES ENVIRONMENT "LAN_DAYS=1")
# The gateway cut off for a simulated day and at least 25 s, beyond the lease of both profiles
# (lan.xml 10 s, discovery_client.xml Fast DDS's default 20 s): both sides drop the other's
# participant and must discover it again.
foreach(lan_case "lan 208" "discovery_client 211")
  string(REPLACE " " ";" lan_args "${lan_case}")
  list(GET lan_args 0 lan_profile)
  list(GET lan_args 1 lan_domain)
  add_test(NAME lan.${lan_profile}.partition-beyond-lease COMMAND ${LAN_SH} $<TARGET_FILE:plugtherm-sim> ${SIM_DATA}
    ${CMAKE_CURRENT_BINARY_DIR}/it_${lan_profile}_partition_lease ${lan_domain} ${lan_profile} partition)
  set_tests_properties(lan.${lan_profile}.partition-beyond-lease PROPERTIES RUN_SERIAL TRUE TIMEOUT 240
    SKIP_RETURN_CODE 77 ENVIRONMENT "LAN_DAYS=16;LAN_CUT_MIN_S=25")
endforeach()
# Three trainers for 64 zones, one killed and off the LAN for a simulated day, then back: its zones
# move to the survivors and back to it, and no transition is lost (tests/lan/trainers_lan.sh).
add_test(NAME lan.trainers.takeover COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lan/trainers_lan.sh $<TARGET_FILE:plugtherm-sim>
  ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_lan_trainers 150)
set_tests_properties(lan.trainers.takeover PROPERTIES RUN_SERIAL TRUE TIMEOUT 900 SKIP_RETURN_CODE 77)
# The same through a discovery server beside the simulator (the agents on discovery_client.xml, the
# trainers on discovery_super_client.xml), with 48 zones: the trainers find each other, and lose
# and regain trainer1, through the server alone.
add_test(NAME lan.trainers.discovery_client COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lan/trainers_lan.sh
  $<TARGET_FILE:plugtherm-sim> ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/it_lan_trainers_ds 151 discovery_client)
set_tests_properties(lan.trainers.discovery_client PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 SKIP_RETURN_CODE 77
  ENVIRONMENT "LAN_ZONES=48")
# A slow and lossy link: every host's way out held (netns_lan.sh says how much for each fault) by
# plugtherm-delay-queue on NFQUEUE, which needs libnetfilter-queue; without it tc netem, where the
# kernel has sch_netem, or skipped.
pkg_check_modules(NETFILTER_QUEUE QUIET IMPORTED_TARGET libnetfilter_queue)
set(LAN_DELAY_ENV "")
if(NETFILTER_QUEUE_FOUND)
  add_executable(plugtherm-delay-queue lan/delay_queue.cc)
  target_include_directories(plugtherm-delay-queue PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(plugtherm-delay-queue PRIVATE PkgConfig::NETFILTER_QUEUE)
  set(LAN_DELAY_ENV "LAN_DELAY_QUEUE=$<TARGET_FILE:plugtherm-delay-queue>")
else()
  message(STATUS "libnetfilter_queue not found: lan.lan.delay and the like need tc netem or are skipped")
endif()
# Each lockstep step waits for a round trip, so a day takes about a minute at 200 ms a path. The
# delayed partition (100 ms, only around the cut) cuts the gateway off for a simulated day and at
# least 25 s, beyond lan.xml's lease; it heals on Tuesday, around that morning's retrain, so a sixth
# day gives the agents Wednesday's to show that remote retrains are back.
foreach(lan_case "lan delay 208 1" "lan jitter 208 1" "lan reorder 208 1" "lan delay-partition 208 6")
  string(REPLACE " " ";" lan_args "${lan_case}")
  list(GET lan_args 1 lan_fault)
  list(GET lan_args 2 lan_domain)
  list(GET lan_args 3 lan_days)
  set(lan_name lan.lan.${lan_fault})
  set(lan_env LAN_DAYS=${lan_days} ${LAN_DELAY_ENV})
  if(lan_fault STREQUAL delay-partition)
    set(lan_name lan.lan.delay-partition-beyond-lease)
    list(APPEND lan_env LAN_CUT_MIN_S=25)
  endif()
  add_test(NAME ${lan_name} COMMAND ${LAN_SH} $<TARGET_FILE:plugtherm-sim> ${SIM_DATA}
    ${CMAKE_CURRENT_BINARY_DIR}/it_lan_${lan_fault} ${lan_domain} lan ${lan_fault})
  set_tests_properties(${lan_name} PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "${lan_env}")
endforeach()

# The Raspberry Pi Zero build (scripts/build-pi.sh, into build-armel/): its unit tests and
# --help under qemu-arm-static -cpu arm1176. Skipped, with the reason, when there is no such build.
if(NOT CMAKE_CROSSCOMPILING)
  set(PLUGTHERM_ARMEL_BUILD_DIR "${PROJECT_SOURCE_DIR}/build-armel" CACHE PATH "the armel cross build that armel.qemu_unit_tests runs")
  add_test(NAME armel.qemu_unit_tests COMMAND ${CMAKE_COMMAND} -E env BUILD_DIR=${PLUGTHERM_ARMEL_BUILD_DIR}
    ${PROJECT_SOURCE_DIR}/scripts/test-pi.sh)
  set_tests_properties(armel.qemu_unit_tests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500)
  # A model trained here is decided with on armel, and Transitions Books cross both ways.
  add_test(NAME armel.crossarch COMMAND ${PROJECT_SOURCE_DIR}/tests/crossarch/crossarch.sh
    $<TARGET_FILE:plugtherm-crossarch> ${PLUGTHERM_ARMEL_BUILD_DIR}/bin/plugtherm-crossarch ${CMAKE_CURRENT_BINARY_DIR}/crossarch)
  set_tests_properties(armel.crossarch PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  # dist/'s Raspberry Pi OS bundle (scripts/bundle-pi.sh) in an otherwise empty root under qemu.
  add_test(NAME armel.bundle COMMAND ${PROJECT_SOURCE_DIR}/tests/pi/bundle_test.sh ${PLUGTHERM_ARMEL_BUILD_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/bundle)
  set_tests_properties(armel.bundle PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  # The emulated armel agent and the native trainer over DDS (TCP: docs/pi-zero.md), domain 187.
  add_test(NAME armel.edge_trainer_dds COMMAND ${PROJECT_SOURCE_DIR}/tests/pi/edge_trainer_e2e.sh
    $<TARGET_FILE:plugtherm-sim> $<TARGET_FILE:plugtherm-trainer> $<TARGET_FILE:plugtherm-dash>
    ${PLUGTHERM_ARMEL_BUILD_DIR}/bin/plugtherm-edge ${SIM_DATA} ${CMAKE_CURRENT_BINARY_DIR}/edge_trainer_dds 187)
  set_tests_properties(armel.edge_trainer_dds PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
  # dist/'s armel .deb in a Debian 12 armel root: install, upgrade, remove, purge; units; lintian.
  add_test(NAME armel.deb COMMAND ${CMAKE_COMMAND} -E env BUILD_DIR=${PLUGTHERM_ARMEL_BUILD_DIR}
    WORK=${CMAKE_CURRENT_BINARY_DIR}/armel_deb PLUGTHERM_DASH=$<TARGET_FILE:plugtherm-dash>
    ${PROJECT_SOURCE_DIR}/scripts/test-deb-pi.sh)
  set_tests_properties(armel.deb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
endif()
add_test(NAME cli.version COMMAND ${CMAKE_COMMAND} -DPROGRAMS=$<TARGET_FILE:plugtherm-edge>|$<TARGET_FILE:plugtherm-dash>|$<TARGET_FILE:plugtherm-trainer>|$<TARGET_FILE:plugtherm-sim>
  -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/version_test.cmake)
# Every bad value of issue 12 through the real programs: non-zero exit, the value named.
add_test(NAME cli.bad_values COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:plugtherm-sim> -DEDGE=$<TARGET_FILE:plugtherm-edge>
  -DDASH=$<TARGET_FILE:plugtherm-dash> -DDATA=${PROJECT_SOURCE_DIR}/zone_sim/data -DDOMAIN=189
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_values -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_values_test.cmake)
# Cyclone DDS 0.10 against live plugtherm processes: every topic, both directions (domains 200, 201).
add_subdirectory(interop)
