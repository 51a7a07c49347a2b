# Wound 3D reconstruction and measurement (pipeline/wound), against the wound simulator and
# OpenCV's sample chessboard photos.
pedis_add_test(test_wound_calibration SOURCES wound/test_wound_calibration.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_wound_calibration_data SOURCES wound/test_wound_calibration_data.cpp LIBS pedis_pipeline LABEL data)
pedis_add_test(test_wound_measurement SOURCES wound/test_wound_measurement.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_wound_pipeline SOURCES wound/test_wound_pipeline.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_wound_review SOURCES wound/test_wound_review.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_wound_multiview SOURCES wound/test_wound_multiview.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_wound_bundle SOURCES wound/test_wound_bundle.cpp LIBS pedis_pipeline LABEL unit)
pedis_add_test(test_wound_bad_input SOURCES wound/test_wound_bad_input.cpp
  LIBS pedis_pipeline ${OpenCV_LIBS} opencv_aruco LABEL integration)
target_include_directories(test_wound_bad_input SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Full-size (4000 x 3000) simulated photos through the whole workflow on its reduced working levels.
pedis_add_test(test_wound_fullsize SOURCES wound/test_wound_fullsize.cpp LIBS pedis_pipeline LABEL integration)
# The same accuracy checks on dark skin (simulation seed 1, and seed 21 with a dark tone).
pedis_add_test(test_wound_dark_skin SOURCES wound/test_wound_measurement.cpp LIBS pedis_pipeline LABEL integration)
target_compile_definitions(test_wound_dark_skin PRIVATE PEDIS_WOUND_DARK_SKIN)
# The depth colour map of the wound's 3D view (computed on the review's worker).
pedis_add_test(test_wound_depth_map SOURCES wound/test_wound_depth_map.cpp LIBS pedis_pipeline LABEL unit)
