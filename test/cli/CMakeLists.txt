# The command-line parser every program uses (common/cli), without any program.
concord_add_test(test_cli SOURCES test_cli.cpp LIBS concord_cli LABELS unit)
