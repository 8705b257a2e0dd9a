concord_add_test(test_data_dir SOURCES test_data_dir.cpp LIBS concord_paths)
