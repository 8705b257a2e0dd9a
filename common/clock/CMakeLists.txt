# The clock helpers (header only).
add_library(concord_clock INTERFACE)
concord_export(concord_clock clock)
