# A closed loop of 1000 ticks: not under the sanitizers (NO_SANITIZE: 45 s in the first, -O3 sanitizer build; the
# nodes' and solver's tests run the same code).
concord_add_test(test_centralized_trot SOURCES test_centralized_trot.cpp LIBS concord_in_process
                 LABELS component TIMEOUT 600 NO_SANITIZE)
