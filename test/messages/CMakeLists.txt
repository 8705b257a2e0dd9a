concord_add_test(test_translate SOURCES test_translate.cpp
                 LIBS concord_messages concord_config concord_rbd LABELS unit)
