# Code generation for the IDL messages, at build time and into the build tree only:
#   imp_idl_fastdds - fastddsgen (no -typeobject) output, compiled against Fast DDS 2.9
#   imp_idl_cyclone - idlc (C) output, compiled against Cyclone DDS 0.10
# Generated code is compiled without the project's warning flags. The value types, topic table and
# both backends' converters are generated from the same IDL by idl/generate.py
# (components/contract).

enable_language(C)  # idlc generates C

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_program(IMP_FASTDDSGEN fastddsgen REQUIRED)

set(IMP_IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/impedance.idl)

# --- Fast DDS -------------------------------------------------------------------------------------
set(IMP_FASTDDS_GEN_ROOT ${CMAKE_CURRENT_BINARY_DIR}/fastdds_gen)
set(IMP_FASTDDS_GEN_DIR ${IMP_FASTDDS_GEN_ROOT}/imp_idl_fastdds)
set(IMP_FASTDDS_GEN_FILES
  ${IMP_FASTDDS_GEN_DIR}/impedance.cxx
  ${IMP_FASTDDS_GEN_DIR}/impedance.h
  ${IMP_FASTDDS_GEN_DIR}/impedancePubSubTypes.cxx
  ${IMP_FASTDDS_GEN_DIR}/impedancePubSubTypes.h)
add_custom_command(
  OUTPUT ${IMP_FASTDDS_GEN_FILES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${IMP_FASTDDS_GEN_DIR}
  COMMAND ${IMP_FASTDDSGEN} -replace -d ${IMP_FASTDDS_GEN_DIR} ${IMP_IDL_FILE}
  DEPENDS ${IMP_IDL_FILE}
  COMMENT "fastddsgen: generating Fast DDS types from impedance.idl"
  VERBATIM)

add_library(imp_idl_fastdds STATIC ${IMP_FASTDDS_GEN_FILES})
target_include_directories(imp_idl_fastdds SYSTEM PUBLIC $<BUILD_INTERFACE:${IMP_FASTDDS_GEN_ROOT}>)
target_link_libraries(imp_idl_fastdds PUBLIC fastrtps fastcdr)
set_target_properties(imp_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(Imp::idl_fastdds ALIAS imp_idl_fastdds)

# --- Cyclone DDS ----------------------------------------------------------------------------------
# idlc_generate writes impedance.c/.h into this directory's binary dir and yields an INTERFACE
# target carrying the generated sources; they are compiled once, into imp_idl_cyclone.
idlc_generate(TARGET imp_idl_cyclone_sources FILES ${IMP_IDL_FILE})

add_library(imp_idl_cyclone STATIC)
target_link_libraries(imp_idl_cyclone PRIVATE imp_idl_cyclone_sources PUBLIC CycloneDDS::ddsc)
target_include_directories(imp_idl_cyclone SYSTEM PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
set_target_properties(imp_idl_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(Imp::idl_cyclone ALIAS imp_idl_cyclone)
