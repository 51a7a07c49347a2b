pedis_add_test(test_vtkview SOURCES gui/test_vtkview.cpp LIBS pedis_widgets LABEL gui)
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
# The wound review end to end on a simulated wound session: brush and polygon edits of the
# outline, undo/redo, exudate score, save and re-open, relative only without a marker.
pedis_add_test(test_wound_review_gui SOURCES gui/test_wound_review_gui.cpp LIBS pedis_app LABEL gui)
