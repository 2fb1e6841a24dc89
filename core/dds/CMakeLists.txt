# Types generated from idl/plugtherm.idl by fastddsgen at build time, and the DDS layer.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(GEN_DIR ${CMAKE_BINARY_DIR}/generated)
set(IDL ${PROJECT_SOURCE_DIR}/idl/plugtherm.idl)
set(GEN_SOURCES ${GEN_DIR}/plugtherm.cxx ${GEN_DIR}/plugthermPubSubTypes.cxx ${GEN_DIR}/plugthermTypeObject.cxx)
add_custom_command(
  OUTPUT ${GEN_SOURCES} ${GEN_DIR}/plugtherm.h ${GEN_DIR}/plugthermPubSubTypes.h ${GEN_DIR}/plugthermTypeObject.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_DIR}
  COMMAND ${FASTDDSGEN} -typeobject -replace -d ${GEN_DIR} ${IDL}
  DEPENDS ${IDL}
  COMMENT "fastddsgen idl/plugtherm.idl")

add_library(plugtherm_msgs STATIC ${GEN_SOURCES})
target_include_directories(plugtherm_msgs SYSTEM PUBLIC ${GEN_DIR})
target_link_libraries(plugtherm_msgs PUBLIC fastrtps fastcdr)
target_compile_options(plugtherm_msgs PRIVATE -w)
# The generated type-object code does not compile as C++20 (fastcdr 1.0 comparison operators).
set_target_properties(plugtherm_msgs PROPERTIES CXX_STANDARD 17)

add_library(plugtherm_dds STATIC dds_node.cc domain.cc cdr.cc security.cc fastdds_security.cc qos_presets.cc conversions.cc mqtt_house_json.cc)
target_include_directories(plugtherm_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plugtherm_dds PUBLIC plugtherm_core plugtherm_msgs)
