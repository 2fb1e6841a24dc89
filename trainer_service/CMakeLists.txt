add_library(plugtherm_trainer STATIC trainer_service.cc zone_assignment.cc)
target_include_directories(plugtherm_trainer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plugtherm_trainer PUBLIC plugtherm_dds Threads::Threads)

add_executable(plugtherm-trainer main.cc)
target_link_libraries(plugtherm-trainer PRIVATE plugtherm_trainer CLI11::CLI11)
