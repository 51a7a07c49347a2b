# pedis_qimage: the one converter between io images and QImage (QtGui only). The PDF report and
# the webcam source link it without pedis_widgets (which pulls in Qt Widgets and VTK).
add_library(pedis_qimage STATIC ImageConvert.cpp)
target_include_directories(pedis_qimage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_qimage PUBLIC Qt6::Gui pedis_io)

# pedis_widgets: Qt widgets only, no algorithms (those live in pedis_pipeline).
add_library(pedis_widgets STATIC VtkView.cpp VtkViewContext.cpp StageListView.cpp MeasurementTable.cpp OptionsForm.cpp
  CameraPreviewGrid.cpp CalibrationWizard.cpp CaptureDialog.cpp ChessboardWizard.cpp
  WoundCaptureDialog.cpp SegmentationView.cpp
  WoundImageView.cpp WoundMeasurementsPanel.cpp WoundReviewPanel.cpp WoundImportDialog.cpp ScalarBar.cpp
  QualityBanner.cpp)
target_include_directories(pedis_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_widgets
  PUBLIC Qt6::Widgets pedis_pipeline pedis_qimage
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
          VTK::FiltersSources VTK::FiltersCore VTK::CommonColor VTK::RenderingAnnotation)

# The follow-up chart of the records (Qt Charts): its own library, so that the other widgets do
# not pull in Qt Charts and Qt SQL.
add_library(pedis_followup_chart STATIC FollowUpChart.cpp)
target_include_directories(pedis_followup_chart PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_followup_chart PUBLIC Qt6::Widgets Qt6::Charts pedis_records)
