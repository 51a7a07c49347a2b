pedis_add_test(test_point_index SOURCES geometry/test_point_index.cpp LIBS pedis_pipeline pedis_pcl LABEL unit)
