pedis_add_test(test_cli SOURCES app/test_cli.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_cli pedis-cli)
# The plausibility checks (issue 19 part 6) through pedis-cli reconstruct: a normal simulated
# pair is ok; one foot scaled by 1.05 raises length_asymmetry, in measurements.json, --json and
# on stderr.
pedis_add_test(test_quality_cli SOURCES app/test_quality_cli.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_quality_cli pedis-cli)
# Issue 18's bad-input matrix: exit code, message and earlier results byte-identical per case.
pedis_add_test(test_bad_inputs SOURCES app/test_bad_inputs.cpp LIBS pedis_pipeline LABEL integration)
add_dependencies(test_bad_inputs pedis-cli)
