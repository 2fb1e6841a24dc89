# Every value that used to be accepted and produce garbage (issue 12), through the real programs:
# each must exit non-zero with a message naming the value. Nothing here reaches DDS: each value is
# refused before a node starts (the edge validates its whole configuration first).
set(B ${DATA}/buildings/athens_office.toml)
set(W ${DATA}/weather/GRC_Athens.167160_IWEC.epw)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(ENV{PLUGTHERM_DOMAIN_ID} ${DOMAIN})
set(failures "")
set(cases 0)

# Runs the command (after NAME and the regex the message must match); records a failure when it
# exits 0 or its stderr does not match.
function(expect_refused name regex)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  math(EXPR n "${cases} + 1")
  set(cases ${n} PARENT_SCOPE)
  if(rc EQUAL 0 OR NOT "${err}${out}" MATCHES "${regex}")
    string(SUBSTRING "${err}${out}" 0 300 said)
    set(failures "${failures}\n  ${name}: rc=${rc}, expected /${regex}/, said: ${said}" PARENT_SCOPE)
  endif()
endfunction()

# --- building TOML: one key of the Athens office changed at a time
file(READ ${B} office)
function(building_case name regex from to)
  string(REPLACE "${from}" "${to}" text "${office}")
  if(text STREQUAL office)
    message(FATAL_ERROR "building case ${name}: '${from}' not in ${B}")
  endif()
  file(WRITE ${OUT}/${name}.toml "${text}")
  expect_refused(building.${name} "${regex}" ${SIM} run --building ${OUT}/${name}.toml --weather ${W} --controller rbc:21
                 --days 1 --json ${OUT}/${name}.json)
  set(cases ${cases} PARENT_SCOPE)
  set(failures "${failures}" PARENT_SCOPE)
endfunction()
building_case(infiltration_zero "infiltration_ach = 0" "infiltration_ach = 0.7" "infiltration_ach = 0")
building_case(cop_order "max_cop = 6 outside 8" "min_cop = 1.0" "min_cop = 8.0")
building_case(comfort_order "comfort_winter_high_c" "comfort_winter_low_c = 20.0" "comfort_winter_low_c = 25.0")
building_case(shgc_above_one "shgc\\[0\\] = 1.5" "shgc = [0.45," "shgc = [1.5,")
building_case(angle_above_90 "shgc_angle_deg\\[[0-9]+\\] = 95" "80.0, 90.0]" "80.0, 95.0]")
expect_refused(bestest.infiltration_zero "infiltration_ach = 0" ${SIM} bestest --case 600 --weather ${W}
               --building ${OUT}/infiltration_zero.toml --json)

# --- controller keys (plugtherm-sim --controller-config; the edge reads the same keys)
function(controller_case name regex text)
  file(WRITE ${OUT}/${name}.toml "${text}\n")
  expect_refused(controller.${name} "${regex}" ${SIM} run --building ${B} --weather ${W} --controller nfq --days 1
                 --controller-config ${OUT}/${name}.toml --json ${OUT}/${name}.json)
  set(cases ${cases} PARENT_SCOPE)
  set(failures "${failures}" PARENT_SCOPE)
endfunction()
controller_case(met_zero "metabolic_rate_met = 0" "metabolic_rate_met = 0.0")
controller_case(clothing_negative "clothing_winter_clo = -1" "clothing_winter_clo = -1.0")
controller_case(clothing_absurd "clothing_summer_clo = 40" "clothing_summer_clo = 40.0")
controller_case(floor_above_one "exploration_floor = 2" "exploration_floor = 2.0")
controller_case(sigma_negative "exploration_sigma = -1" "exploration_sigma = -1.0")
controller_case(epochs_huge "nfq_epochs = 1000000000 outside" "nfq_epochs = 1000000000")
controller_case(iterations_huge "nfq_iterations = 1000000000 outside" "nfq_iterations = 1000000000")
controller_case(epochs_fraction "nfq_epochs' = 2.5 must be a whole number" "nfq_epochs = 2.5")
string(REPEAT "10, " 499 layers)
set(layers "${layers}10")
controller_case(layers_500 "at most 8 hidden layers" "hidden_units = [${layers}]")
controller_case(width_huge "hidden_units" "hidden_units = [100000]")
controller_case(period_zero "period_s' = 0 is outside|period_s = 0 outside" "period_s = 0")
controller_case(period_mismatch "period_s = 300 but the simulator steps 600 s" "period_s = 300")

# --- plugtherm-edge: its TOML and its flags, one rule
function(edge_case name regex text)
  file(WRITE ${OUT}/edge_${name}.toml "zone_id = \"z1\"\nstate_dir = \"${OUT}/edge_state\"\n${text}\n")
  expect_refused(edge.${name} "${regex}" ${EDGE} --config ${OUT}/edge_${name}.toml ${ARGN})
  set(cases ${cases} PARENT_SCOPE)
  set(failures "${failures}" PARENT_SCOPE)
endfunction()
file(MAKE_DIRECTORY ${OUT}/edge_state)
edge_case(period_zero "period_s = 0 outside" "period_s = 0")
edge_case(period_negative "period_s' = -600 is outside|period_s = -600 outside" "period_s = -600")
edge_case(comfort_limit_negative "comfort_limit = -0.5" "comfort_limit = -0.5")
edge_case(month_13 "summer_first_month' = 13|summer_first_month = 13" "summer_first_month = 13")
edge_case(hour_25 "occupied_from_hour' = 25|occupied_from_hour = 25" "occupied_from_hour = 25")
edge_case(hours_reversed "occupied_until_hour' must be later than occupied_from_hour" "occupied_from_hour = 20\noccupied_until_hour = 10")
edge_case(week_bad "key 'occupancy': occupancy 'mon-fri 09-07': '09-07' is not an hour span" "occupancy = \"mon-fri 09-07\"")
edge_case(initial_setpoint "initial_setpoint_c = 40 outside" "initial_setpoint_c = 40.0")
edge_case(timeout_inf_toml "remote_timeout_s = inf outside" "remote_timeout_s = inf")
edge_case(flag_tradeoff_nan "tradeoff.*nan" "" --tradeoff nan)
edge_case(flag_tradeoff_high "tradeoff = 2 outside" "" --tradeoff 2)
edge_case(flag_timeout_nan "remote-timeout.*nan" "" --remote-timeout nan)
edge_case(flag_timeout_inf "remote-timeout.*inf" "" --remote-timeout inf)
edge_case(flag_timeout_zero "remote_timeout_s = 0 outside" "" --remote-timeout 0)
edge_case(flag_seed_negative "seed.*-1" "" --seed -1)
edge_case(flag_hour "--occupancy: occupancy 'mon 06-30': '06-30' is not an hour span" "" --occupancy "mon 06-30")
edge_case(flag_week_empty "--occupancy: occupancy 'sat': 'sat' has no hour span" "" --occupancy sat)
string(REPEAT "z" 300 long_zone)
edge_case(zone_long "zone_id of 300 characters" "" --zone ${long_zone})
edge_case(zone_quote "zone_id 'a'b'" "" --zone "a'b")

# --- plugtherm-sim run: --tradeoff and --seed for every controller, weather
foreach(controller rbc:21 schedule oracle nfq)
  string(REPLACE ":" "_" tag ${controller})
  expect_refused(run.tradeoff_nan.${tag} "tradeoff" ${SIM} run --building ${B} --weather ${W} --controller ${controller}
                 --days 1 --tradeoff nan --json ${OUT}/t_${tag}.json)
endforeach()
expect_refused(run.tradeoff_nan.distributed "tradeoff: 'nan' is not a finite number" ${SIM} run --building ${B} --weather ${W}
               --controller nfq --days 1 --distributed --state-dir ${OUT}/dist --tradeoff nan --json ${OUT}/d.json)
expect_refused(run.tradeoff_high.rbc "tradeoff = 1.5 outside" ${SIM} run --building ${B} --weather ${W} --controller rbc:21
               --days 1 --tradeoff 1.5 --json ${OUT}/t.json)
expect_refused(run.seed_negative "seed.*-1" ${SIM} run --building ${B} --weather ${W} --controller rbc:21 --days 1 --seed -1
               --json ${OUT}/s.json)
expect_refused(run.threads_zero "run: threads = 0 outside 1..256" ${SIM} run --building ${B} --weather ${W} --controller rbc:21
               --days 1 --threads 0 --json ${OUT}/th.json)
expect_refused(run.threads_word "threads: 'two' is not a whole number" ${SIM} run --building ${B} --weather ${W}
               --controller rbc:21 --days 1 --threads two --json ${OUT}/th.json)
file(WRITE ${OUT}/mwh.csv "time,price\n0,0.25\n900,120.5\n")  # EUR/MWh where EUR/kWh belongs
expect_refused(run.tariff_mwh "tariff .*mwh.csv line 3 column price" ${SIM} run --building ${B} --weather ${W}
               --controller rbc:21 --days 1 --tariff ${OUT}/mwh.csv --json ${OUT}/t.json)
expect_refused(compare.tariff_column "no column 'Peak'" ${SIM} compare --building ${B} --weather ${W} --days 1
               --tariff ${DATA}/prices/boptest_belgium.csv:Peak --json ${OUT}/t.json)
expect_refused(run.no_meter_without_mqtt "no-energy-meter is the house over --mqtt" ${SIM} run --building ${B} --weather ${W}
               --controller nfq --days 1 --no-energy-meter --json ${OUT}/t.json)
expect_refused(run.no_meter_ideal_system "at most 100000 W rated power" ${SIM} run --building ${DATA}/buildings/bestest900.toml
               --weather ${W} --controller nfq --days 1 --no-energy-meter --mqtt mqtt://127.0.0.1:1 --json ${OUT}/t.json)
file(STRINGS ${W} epw_lines)
list(GET epw_lines 20 row)
string(REPLACE "," ";" fields "${row}")
list(REMOVE_AT fields 7)
list(INSERT fields 7 "45.0")  # a January night in Athens
string(REPLACE ";" "," bad_row "${fields}")
list(REMOVE_AT epw_lines 20)
list(INSERT epw_lines 20 "${bad_row}")
string(REPLACE ";" "\n" epw_text "${epw_lines}")
file(WRITE ${OUT}/dew.epw "${epw_text}\n")
expect_refused(weather.dew_above_dry "line 21 field 8 \\(dew point temperature\\)" ${SIM} run --building ${B}
               --weather ${OUT}/dew.epw --controller rbc:21 --days 1 --json ${OUT}/w.json)

# --- smaller
set(PMV ${SIM} pmv --tr 22 --vr 0.1 --rh 50 --met 1.2 --clo 0.5)
# An empty argument does not survive a function's ARGN: this one is run here.
execute_process(COMMAND ${SIM} pmv --ta "" --tr 22 --vr 0.1 --rh 50 --met 1.2 --clo 0.5 RESULT_VARIABLE rc ERROR_VARIABLE err)
math(EXPR cases "${cases} + 1")
if(rc EQUAL 0 OR NOT err MATCHES "--ta: '' is not a finite number")
  set(failures "${failures}\n  pmv.ta_empty: rc=${rc}: ${err}")
endif()
expect_refused(pmv.ta_1000 "air_temp_c = 1000 outside" ${PMV} --ta 1000)
expect_refused(pmv.wme_negative "external_work_met = -5 outside" ${PMV} --ta 22 --wme -5)
expect_refused(pmv.ta_inf "--ta: 'inf' is not a finite number" ${PMV} --ta inf)
expect_refused(dash.echo_timeout_negative "--timeout" ${DASH} echo zone_state --timeout -1)
expect_refused(dash.echo_timeout_nan "--timeout: 'nan'" ${DASH} echo zone_state --timeout nan)
expect_refused(dash.echo_zone_long "zone_id of 300 characters" ${DASH} echo zone_state --zone ${long_zone} --once)

if(failures)
  message(FATAL_ERROR "accepted or not named:${failures}")
endif()
message(STATUS "${cases} bad values refused by name")
