# The command-line parser every program uses.
add_library(concord_cli cli.cpp)
concord_export(concord_cli cli)
concord_warnings(concord_cli)
