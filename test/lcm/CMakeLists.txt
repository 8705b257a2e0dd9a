concord_add_test(test_lcm_messages SOURCES test_messages.cpp LIBS concord::lcm_util LABELS unit)
concord_add_test(test_lcm_validate SOURCES test_validate.cpp LIBS concord::lcm_util LABELS unit)
concord_add_test(test_lcm_message_filter SOURCES test_message_filter.cpp LIBS concord::lcm_util
                 LABELS unit)
# memq:// is LCM's in-process transport: no network, so a unit test.
concord_add_test(test_lcm_memq SOURCES test_memq.cpp LIBS concord::lcm_util LABELS unit)
concord_add_test(test_lcm_receive SOURCES test_receive.cpp LIBS concord::lcm_util LABELS unit)
