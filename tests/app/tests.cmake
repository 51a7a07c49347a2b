pedis_add_test(test_cli SOURCES app/test_cli.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_cli pedis-cli)
# Issue 18's bad-input matrix: exit code, message and earlier results byte-identical per case.
pedis_add_test(test_bad_inputs SOURCES app/test_bad_inputs.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_bad_inputs pedis-cli)
