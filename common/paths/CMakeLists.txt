# Where the programs find concord's data (config/, models/): $CONCORD_DATA_DIR, or relative to the
# executable, installed (<prefix>/bin -> <prefix>/share/concord) or in the build tree
# (build/share/concord, made by the top-level CMakeLists); docs/install.md.
add_library(concord_paths data_dir.cpp)
concord_export(concord_paths paths)
target_compile_definitions(concord_paths PRIVATE CONCORD_BIN_TO_DATA="${CONCORD_BIN_TO_DATA}")
target_link_libraries(concord_paths PRIVATE concord_config)
concord_warnings(concord_paths)
