# The MQTT client alone: the edge agent's, and the simulator's when it plays the house (--mqtt).
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET GLOBAL libmosquitto)
add_library(plugtherm_mqtt STATIC mqtt/mqtt_client.cc)
target_include_directories(plugtherm_mqtt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plugtherm_mqtt PUBLIC plugtherm_core PRIVATE PkgConfig::MOSQUITTO Threads::Threads)

add_library(plugtherm_edge STATIC edge_agent.cc remote_retrainer.cc agent_config.cc model_acceptance.cc home_link.cc changeover_store.cc
  sources/reading_source.cc sources/reading_set.cc sources/running_state.cc sources/presence.cc sources/price.cc outputs/setpoint_sink.cc
  home_assistant/discovery.cc home_assistant/commands.cc home_assistant/user_settings.cc home_assistant/hvac_action.cc
  safety/safety_guard.cc)
find_package(nlohmann_json REQUIRED)
target_include_directories(plugtherm_edge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plugtherm_edge PUBLIC plugtherm_dds PkgConfig::TOMLPP plugtherm_mqtt PRIVATE nlohmann_json::nlohmann_json)

add_executable(plugtherm-edge main.cc)
target_link_libraries(plugtherm-edge PRIVATE plugtherm_edge CLI11::CLI11)
