# Colour-camera foot rig (line-grid document): calibration, segmentation, carving, surface,
# the foot-color workflow, and the Middlebury import / carve command.
pedis_add_test(test_colour_calibration SOURCES colourfoot/test_colour_calibration.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_colour_foot SOURCES colourfoot/test_colour_foot.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_colour_carve_data SOURCES colourfoot/test_colour_carve_data.cpp LIBS pedis_pipeline LABEL data)
