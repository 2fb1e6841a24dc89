cmake_minimum_required(VERSION 3.22)
project(plugtherm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PLUGTHERM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLUGTHERM_BUILD_TESTS "Build unit and integration tests" ON)
option(PLUGTHERM_BUILD_BENCH "Build plugtherm-bench (Google Benchmark)" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(PLUGTHERM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# plugtherm/version.h: PLUGTHERM_VERSION for every program's --version (and the packages).
configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/include/plugtherm/version.h @ONLY)
include_directories(${CMAKE_BINARY_DIR}/include)

add_subdirectory(core)
add_subdirectory(zone_sim)
add_subdirectory(edge_agent)
add_subdirectory(trainer_service)
add_subdirectory(dashboard_cli)

if(PLUGTHERM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(ZLIB REQUIRED)
  add_subdirectory(tests)
endif()
