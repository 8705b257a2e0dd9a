# The clock helpers (header only).
add_library(concord_clock INTERFACE)
target_include_directories(concord_clock INTERFACE ${PROJECT_SOURCE_DIR})
