# Wound segmentation and tissue classes (ulcer document §1.4.1; issue #8 items 5-6). The suites
# link only the libraries they use (not all of pedis_pipeline) so that they build on their own.
pedis_add_test(test_woundtissue SOURCES woundtissue/test_woundtissue.cpp
  LIBS pedis_segmentation LABEL unit)
pedis_add_test(test_woundtissue_sim SOURCES woundtissue/test_woundtissue_sim.cpp
  LIBS pedis_segmentation pedis_sim_wound LABEL integration)
pedis_add_test(test_woundtissue_data SOURCES woundtissue/test_woundtissue_data.cpp
  LIBS pedis_segmentation LABEL data)
# Benchmark, not a test: trains on FUSeg 0-499, prints every method's figures on 500-599.
add_executable(bench_woundtissue_fuseg woundtissue/bench_woundtissue_fuseg.cpp)
target_link_libraries(bench_woundtissue_fuseg PRIVATE pedis_segmentation)
target_compile_definitions(bench_woundtissue_fuseg PRIVATE PEDIS_SHARED_DATA="${PEDIS_SHARED_DATA}")
# The learned U-Net (method net, resources/wound/fuseg_unet.onnx from tools/wound/train_unet.py).
pedis_add_test(test_woundnet SOURCES woundtissue/test_woundnet.cpp
  LIBS pedis_segmentation LABEL unit)
# wound eval's figures (issue #21): small wounds, photos without wound, the report split's names.
pedis_add_test(test_woundeval SOURCES woundtissue/test_woundeval.cpp
  LIBS pedis_segmentation LABEL unit)
pedis_add_test(test_woundnet_data SOURCES woundtissue/test_woundnet_data.cpp
  LIBS pedis_segmentation LABEL data)
