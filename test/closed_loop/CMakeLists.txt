concord_add_test(test_centralized_trot SOURCES test_centralized_trot.cpp LIBS concord_in_process
                 LABELS component TIMEOUT 600)
