# imp::mcap (Imp::mcap): an MCAP writer and reader written from the spec (https://mcap.dev/spec),
# with zstd and lz4 chunk compression; imp_mcap: info and recover commands.

find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMP_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(IMP_LZ4 REQUIRED IMPORTED_TARGET liblz4)

add_library(imp_mcap_lib STATIC
  src/compression.cc
  src/format.cc
  src/reader.cc
  src/recover.cc
  src/writer.cc)
target_include_directories(imp_mcap_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(imp_mcap_lib PUBLIC Imp::core
  PRIVATE ZLIB::ZLIB PkgConfig::IMP_ZSTD PkgConfig::IMP_LZ4 Imp::warnings)
add_library(Imp::mcap ALIAS imp_mcap_lib)

add_executable(imp_mcap mcap_main.cc)
target_link_libraries(imp_mcap PRIVATE Imp::mcap Imp::cli Imp::warnings)
