pedis_add_test(test_rasterizer SOURCES simulation/test_rasterizer.cpp LIBS pedis_pipeline LABEL unit)
pedis_add_test(test_foot_phantom SOURCES simulation/test_foot_phantom.cpp LIBS pedis_pipeline LABEL unit)
pedis_add_test(test_rgbd_rig SOURCES simulation/test_rgbd_rig.cpp LIBS pedis_pipeline ${OpenCV_LIBS} VTK::FiltersCore VTK::CommonDataModel LABEL unit)
target_include_directories(test_rgbd_rig SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
pedis_add_test(test_rgbd_session SOURCES simulation/test_rgbd_session.cpp LIBS pedis_pipeline LABEL integration)
# Issue 19 part 5: the simulator's D435 and rig faults against its own truth.
pedis_add_test(test_rgbd_realism SOURCES simulation/test_rgbd_realism.cpp LIBS pedis_pipeline LABEL unit)
# pedis-cli simulate foot-rgbd --realism none|d435 and --export-clouds end to end.
pedis_add_test(test_rgbd_realism_session SOURCES simulation/test_rgbd_realism_session.cpp
  LIBS pedis_pipeline VTK::FiltersCore VTK::CommonDataModel LABEL integration)
