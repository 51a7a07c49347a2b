# pedis_report: the visit's PDF report (QPdfWriter, QtGui), linked by both executables.
add_library(pedis_report STATIC report/Report.cpp report/ReportFollowUp.cpp)
target_include_directories(pedis_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_report PUBLIC pedis_pipeline pedis_records pedis_qimage Qt6::Gui)

# pedis_app: the GUI's main window and wiring (a library so the GUI tests can drive it).
add_library(pedis_app STATIC MainWindow.cpp SessionController.cpp ReportController.cpp FootReviewController.cpp
  AcquisitionController.cpp WoundReviewController.cpp
  Translations.cpp records/RecordsPage.cpp records/PreferencesDialog.cpp records/MainWindowRecords.cpp
  ${CMAKE_SOURCE_DIR}/resources/pedis.qrc)
target_include_directories(pedis_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_app PUBLIC pedis_widgets pedis_followup_chart pedis_records pedis_pipeline pedis_simulators pedis_report
  Qt6::Widgets Qt6::PrintSupport)

# Real devices for the GUI's rigs: webcams through Qt Multimedia (links QtGui, hence here and
# not in pipeline/), OpenNI2 depth cameras (pipeline/acquisition/openni2), each when found.
find_package(Qt6 QUIET COMPONENTS Multimedia)
if(TARGET Qt6::Multimedia)
  add_library(pedis_webcam STATIC devices/WebcamSource.cpp)
  target_include_directories(pedis_webcam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pedis_webcam PUBLIC pedis_acquisition pedis_qimage Qt6::Multimedia)
  target_compile_definitions(pedis_webcam PUBLIC PEDIS_HAVE_QT_MULTIMEDIA)
  target_link_libraries(pedis_app PUBLIC pedis_webcam)
  set_property(GLOBAL APPEND PROPERTY PEDIS_DEVICE_BACKENDS "webcams (Qt Multimedia ${Qt6Multimedia_VERSION})")
else()
  set_property(GLOBAL APPEND PROPERTY PEDIS_DEVICE_BACKENDS_MISSING "webcams (install qt6-multimedia-dev)")
endif()
if(TARGET pedis_openni2)
  target_link_libraries(pedis_app PUBLIC pedis_openni2)
endif()

add_executable(pedis main.cpp)
target_link_libraries(pedis PRIVATE pedis_app)
pedis_vtk_autoinit(pedis)

# pedis-cli: QtCore, plus QtGui on the offscreen platform for `report`; headless rendering
# through OSMesa.
file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(pedis_cli_commands STATIC ${_cli_sources})
target_include_directories(pedis_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_cli_commands PUBLIC pedis_pipeline pedis_simulators pedis_report pedis_records pedis_offscreen VTK::RenderingCore)
# The commands create the renderers: VTK's OpenGL factories must be registered in their sources
# (autoinit on the executable alone, whose main() includes no VTK header, renders nothing).
pedis_vtk_autoinit(pedis_cli_commands)
add_executable(pedis-cli cli_main.cpp)
target_link_libraries(pedis-cli PRIVATE pedis_cli_commands)
pedis_link_offscreen(pedis-cli)

install(TARGETS pedis pedis-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The wound segmentation's default knowledge and U-Net (learned from FUSeg, CC BY-NC 4.0:
# ATTRIBUTION.md).
install(FILES ${CMAKE_SOURCE_DIR}/resources/wound/fuseg_knowledge.json
  ${CMAKE_SOURCE_DIR}/resources/wound/fuseg_unet.onnx
  ${CMAKE_SOURCE_DIR}/resources/wound/ATTRIBUTION.md DESTINATION ${CMAKE_INSTALL_DATADIR}/pedis/wound)
