# The command-line parser every program uses.
add_library(concord_cli cli.cpp)
target_include_directories(concord_cli PUBLIC ${PROJECT_SOURCE_DIR})
concord_warnings(concord_cli)
