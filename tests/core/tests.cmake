pedis_add_test(test_options SOURCES core/test_options.cpp LIBS pedis_pipeline LABEL unit)
pedis_add_test(test_pipeline SOURCES core/test_pipeline.cpp LIBS pedis_pipeline LABEL unit)
pedis_add_test(test_session SOURCES core/test_session.cpp LIBS pedis_pipeline LABEL unit)
pedis_add_test(test_autosave SOURCES core/test_autosave.cpp LIBS pedis_pipeline LABEL unit)
# The cancel contract of core/Progress.h on the slow algorithms (registration with MLS, Poisson,
# Hoppe, dense stereo, bundle adjustment): CancelledError within 2 s of the cancel, latency printed.
pedis_add_test(test_cancel_latency SOURCES core/test_cancel_latency.cpp LIBS pedis_pipeline LABEL integration)
