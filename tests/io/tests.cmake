# The one image codec (io/Images.h: PNG 1/3/4 channels, JPEG) and the one QImage converter
# (widgets/ImageConvert.h, library pedis_qimage).
pedis_add_test(test_images SOURCES io/test_images.cpp LIBS pedis_qimage LABEL unit)
# Point-cloud and mesh files through io/formats (issues 18 and 19 part 1): PCL-, Open3D-,
# MeshLab-style and our own files; refusals; --units auto. The data test compares PCL's own
# test clouds (../shared/data/clouds/pcl_test) with PCL's reader.
pedis_add_test(test_cloud_formats SOURCES io/test_cloud_formats.cpp LIBS pedis_pipeline pedis_pcl LABEL unit)
pedis_add_test(test_cloud_formats_data SOURCES io/test_cloud_formats_data.cpp LIBS pedis_pipeline pedis_pcl LABEL data)
# Issue 18: inputs checked before work (image headers, poses, Middlebury and session cameras,
# commas in cloud names, the view limit) and pedis-cli's staged output folder.
pedis_add_test(test_input_checks SOURCES io/test_input_checks.cpp LIBS pedis_pipeline pedis_cli_commands LABEL unit)
