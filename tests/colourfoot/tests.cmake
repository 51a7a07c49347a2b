# Colour-camera foot rig (line-grid document): calibration, segmentation, carving, surface,
# the foot-color workflow, and the Middlebury import / carve command.
pedis_add_test(test_colour_calibration SOURCES colourfoot/test_colour_calibration.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_colour_foot SOURCES colourfoot/test_colour_foot.cpp LIBS pedis_pipeline LABEL integration)
pedis_add_test(test_colour_surface SOURCES colourfoot/test_colour_surface.cpp LIBS pedis_pipeline pedis_pcl LABEL integration)
pedis_add_test(test_colour_carve_data SOURCES colourfoot/test_colour_carve_data.cpp LIBS pedis_pipeline LABEL data)
# Benchmark (not a test): carving 300 x 120 x 120 mm at 1 mm through five 1280 x 960 views;
# run build/tests/bench_carve by hand.
add_executable(bench_carve colourfoot/bench_carve.cpp)
target_link_libraries(bench_carve PRIVATE pedis_simulators)
target_include_directories(bench_carve PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
pedis_vtk_autoinit(bench_carve)
# Fusion of the RGB-D clouds with the hull (§4): both rigs on one simulated phantom.
pedis_add_test(test_colour_fusion SOURCES colourfoot/test_colour_fusion.cpp LIBS pedis_pipeline pedis_pcl LABEL integration)
set_tests_properties(test_colour_fusion PROPERTIES TIMEOUT 600)
pedis_add_test(test_colour_fusion_fallback SOURCES colourfoot/test_colour_fusion_fallback.cpp LIBS pedis_pipeline pedis_pcl
  LABEL integration)
