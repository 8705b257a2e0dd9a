# Configuration files (config/*.yaml) read into plain structs.
find_package(yaml-cpp REQUIRED)
add_library(concord_config config.cpp reader.cpp scenario.cpp yaml_include.cpp)
target_include_directories(concord_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_config PUBLIC concord_control PRIVATE yaml-cpp)
concord_warnings(concord_config)
