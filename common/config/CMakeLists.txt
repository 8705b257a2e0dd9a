# Configuration files (config/*.yaml) read into plain structs.
find_package(yaml-cpp REQUIRED)
add_library(concord_config config.cpp reader.cpp scenario.cpp yaml_include.cpp)
concord_export(concord_config config)
target_link_libraries(concord_config PUBLIC concord_control PRIVATE yaml-cpp)
concord_warnings(concord_config)
