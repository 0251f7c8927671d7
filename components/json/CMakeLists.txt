# Imp::json — JSON as the project reads and writes it (nlohmann-json, Debian's 3.11).
find_package(nlohmann_json 3.11 REQUIRED)

add_library(imp_json INTERFACE)
add_library(Imp::json ALIAS imp_json)
target_include_directories(imp_json INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(imp_json INTERFACE nlohmann_json::nlohmann_json)
