pedis_add_test(test_feet_registration SOURCES reconstruction/test_feet_registration.cpp
  LIBS pedis_pipeline VTK::FiltersCore VTK::CommonDataModel LABEL integration)
pedis_add_test(test_split_feet SOURCES reconstruction/test_split_feet.cpp LIBS pedis_pipeline LABEL unit)
# Registration from rough poses (#19 part 3): global step, refused views, sway, determinism.
pedis_add_test(test_global_registration SOURCES reconstruction/test_global_registration.cpp
  LIBS pedis_pipeline LABEL integration)
# The foot issue's acceptance over 10 seeds through pedis-cli (about 3 minutes on 2 cores).
pedis_add_test(test_foot_rgbd_accuracy SOURCES reconstruction/test_foot_rgbd_accuracy.cpp
  LIBS pedis_pipeline pedis_pcl LABEL integration)
# Ten seeds in one data-driven function: past QtTest's 300 s function watchdog on a busy machine.
set_tests_properties(test_foot_rgbd_accuracy PROPERTIES TIMEOUT 1200 ENVIRONMENT QTEST_FUNCTION_TIMEOUT=1150000)
# pedis-cli reconstruct on clouds from another rig, one foot alone, and the bad inputs.
pedis_add_test(test_reconstruct_cli SOURCES reconstruction/test_reconstruct_cli.cpp
  LIBS pedis_pipeline LABEL integration)
# Floor, clutter, leg cut and sides found in synthetic camera clouds (issue 19 part 2).
pedis_add_test(test_subject_segmentation SOURCES reconstruction/test_subject_segmentation.cpp
  LIBS pedis_pipeline LABEL integration)
