pedis_add_test(test_vtkview SOURCES gui/test_vtkview.cpp LIBS pedis_widgets LABEL gui)
# The same at a device pixel ratio of 2 (high-DPI screens): frames, picking, handles, point sizes.
add_test(NAME test_vtkview_hidpi
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:test_vtkview>)
set_tests_properties(test_vtkview_hidpi PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "QT_SCALE_FACTOR=2;QT_QPA_PLATFORM_PLUGIN_PATH=;HOME=${CMAKE_CURRENT_BINARY_DIR}/home-test_vtkview_hidpi;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home-test_vtkview_hidpi/.config")
pedis_add_test(test_mainwindow SOURCES gui/test_mainwindow.cpp LIBS pedis_app LABEL gui)
# `make run` without cameras: the window opens on a simulated capture.
add_test(NAME gui_opens_simulated_capture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui/check_run.sh $<TARGET_FILE:pedis-cli> $<TARGET_FILE:pedis>)
set_tests_properties(gui_opens_simulated_capture PROPERTIES LABELS gui TIMEOUT 300)
pedis_add_test(test_followup_chart SOURCES gui/test_followup_chart.cpp LIBS pedis_followup_chart LABEL gui)
# The foot review end to end on a simulated capture: drag a landmark, undo, override, options,
# export, save and re-open.
pedis_add_test(test_foot_review_gui SOURCES gui/test_foot_review_gui.cpp LIBS pedis_app LABEL gui)
add_dependencies(test_foot_review_gui pedis-cli)
# The Records page, the preferences, autosave recovery and printing (issue #7) on SQLite.
pedis_add_test(test_records_gui SOURCES gui/test_records_gui.cpp LIBS pedis_app LABEL gui)
add_dependencies(test_records_gui pedis-cli)
set_tests_properties(test_records_gui PROPERTIES TIMEOUT 600)
# The Records page connects on a worker: an unanswering PostgreSQL server does not freeze the GUI.
pedis_add_test(test_records_connect_gui SOURCES gui/test_records_connect_gui.cpp LIBS pedis_app LABEL gui)
# The review edits (landmark, override, wound outline, exudate score) autosaved, a simulated
# crash, recovery; the saved files untouched until Save (issue #7).
pedis_add_test(test_autosave_edits_gui SOURCES gui/test_autosave_edits_gui.cpp LIBS pedis_app LABEL gui)
add_dependencies(test_autosave_edits_gui pedis-cli)
set_tests_properties(test_autosave_edits_gui PROPERTIES TIMEOUT 900)
# Event-loop latency under 50 ms while the foot and wound pipelines run, a landmark is dragged
# and an edit is re-measured. Alone: a latency measured beside other tests on 2 cores measures
# the scheduler (one tick of 60-80 ms in some 850 at load 3, with no work of the GUI in it).
pedis_add_test(test_gui_latency SOURCES gui/test_gui_latency.cpp LIBS pedis_app LABEL gui)
add_dependencies(test_gui_latency pedis-cli)
set_tests_properties(test_gui_latency PROPERTIES RUN_SERIAL ON)
# Live previews, the tower and line-grid calibration wizards and the capture on simulated rigs.
pedis_add_test(test_acquisition_gui SOURCES gui/test_acquisition_gui.cpp LIBS pedis_app LABEL gui)
add_dependencies(test_acquisition_gui pedis-cli)
set_tests_properties(test_acquisition_gui PROPERTIES TIMEOUT 900)
# The wound review end to end on a simulated wound session: brush and polygon edits of the
# outline, undo/redo, exudate score, save and re-open, relative only without a marker.
pedis_add_test(test_wound_review_gui SOURCES gui/test_wound_review_gui.cpp LIBS pedis_app LABEL gui)
# The wound workflow's chessboard wizard, import with calibration, capture dialog with the
# framing guide and the sharpness indicator, on the simulated wound camera.
pedis_add_test(test_wound_capture_gui SOURCES gui/test_wound_capture_gui.cpp LIBS pedis_app LABEL gui)
# The chessboard wizard on OpenCV's sample chessboard photos (../shared/data).
pedis_add_test(test_chessboard_wizard_data SOURCES gui/test_chessboard_wizard_data.cpp LIBS pedis_widgets LABEL gui)
set_tests_properties(test_chessboard_wizard_data PROPERTIES LABELS "gui;data")
# The wizard's saved calibration reused by the next capture (RGB-D and colour rigs), its date and
# residuals in the status bar, stale or missing calibrations; the colour capture and pipeline.
pedis_add_test(test_capture_workflow_gui SOURCES gui/test_capture_workflow_gui.cpp LIBS pedis_app LABEL gui)
set_tests_properties(test_capture_workflow_gui PROPERTIES TIMEOUT 1200 ENVIRONMENT QTEST_FUNCTION_TIMEOUT=900000)
# The RGB-D rig's IR masks in the Segmentation dock (removed pixels as the reflection filter's).
pedis_add_test(test_segmentation_overlays_gui SOURCES gui/test_segmentation_overlays_gui.cpp LIBS pedis_app LABEL gui)
add_dependencies(test_segmentation_overlays_gui pedis-cli)
set_tests_properties(test_segmentation_overlays_gui PROPERTIES TIMEOUT 600)
# The status bar's calibration follows the workflow on screen (rig, colour rig, mesh, wound).
pedis_add_test(test_calibration_status_gui SOURCES gui/test_calibration_status_gui.cpp LIBS pedis_app LABEL gui)
set_tests_properties(test_calibration_status_gui PROPERTIES TIMEOUT 600)
# The Records page's cosmetics: values at the panels' precision, readable headers in every
# language, no rig calibration in the status bar beside the records (issue #6).
pedis_add_test(test_records_view_gui SOURCES gui/test_records_view_gui.cpp LIBS pedis_app LABEL gui)
# The plausibility flags' banner beside the measurement table (issue 19 part 6): hidden for a
# clean foot, the flag's text and figures for a typed width and a stricter option, gone on undo.
pedis_add_test(test_quality_banner_gui SOURCES gui/test_quality_banner_gui.cpp LIBS pedis_app LABEL gui)
# Issue 20 (items 1-3, 9): the report, the CSV export and the records attach take the review on
# screen (a drag, a typed value), marked edited; the title's "*", "Save changes?" on quit and
# workflow switch; the autosave a second after an edit and its recovery; each workflow's docks,
# its own saved layout, and a minimum size that fits 1366x768.
pedis_add_test(test_document_model_gui SOURCES gui/test_document_model_gui.cpp LIBS pedis_app LABEL gui)
add_dependencies(test_document_model_gui pedis-cli)
set_tests_properties(test_document_model_gui PROPERTIES TIMEOUT 900)
