# The one image codec (io/Images.h: PNG 1/3/4 channels, JPEG) and the one QImage converter
# (widgets/ImageConvert.h, library pedis_qimage).
pedis_add_test(test_images SOURCES io/test_images.cpp LIBS pedis_qimage LABEL unit)
# Issue 18: inputs checked before work (image headers, poses, Middlebury and session cameras,
# commas in cloud names, the view limit) and pedis-cli's staged output folder.
pedis_add_test(test_input_checks SOURCES io/test_input_checks.cpp LIBS pedis_pipeline pedis_cli_commands LABEL unit)
