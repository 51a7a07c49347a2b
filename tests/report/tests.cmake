# Reports and standard exports (issue #7 parts 4-5): pedis-cli report and export on simulated
# foot and wound sessions and on hand-made sessions with known values.
pedis_add_test(test_exports SOURCES report/test_exports.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_exports pedis-cli)
pedis_add_test(test_report SOURCES report/test_report.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_report pedis-cli)
pedis_add_test(test_report_gui SOURCES report/test_report_gui.cpp LIBS pedis_app LABEL gui)
# pedis-cli report --db: the follow-up plot from the records (SQLite).
pedis_add_test(test_report_records SOURCES report/test_report_records.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_report_records pedis-cli)
