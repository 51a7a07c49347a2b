# The one image codec (io/Images.h: PNG 1/3/4 channels, JPEG) and the one QImage converter
# (widgets/ImageConvert.h, library pedis_qimage).
pedis_add_test(test_images SOURCES io/test_images.cpp LIBS pedis_qimage LABEL unit)
