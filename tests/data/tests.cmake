pedis_add_test(test_foot_data SOURCES data/test_foot_data.cpp LIBS pedis_pipeline LABEL data)
pedis_add_test(test_foot_rgbd_shared_phantom SOURCES data/test_foot_rgbd_shared_phantom.cpp
  LIBS pedis_pipeline pedis_pcl LABEL data)
pedis_add_test(test_wound_twoview_data SOURCES data/test_wound_twoview_data.cpp LIBS pedis_pipeline LABEL data)
