# Foot measurement (pipeline/measurement): analytic ground truth (unit), the shared average
# foot (data, skips without ../shared/data), and a girth timing benchmark (not a test).
pedis_add_test(test_foot_measurement SOURCES measurement/test_foot_measurement.cpp
  LIBS pedis_pipeline VTK::FiltersCore VTK::CommonDataModel LABEL unit)
pedis_add_test(test_foot_measurement_data SOURCES measurement/test_foot_measurement_data.cpp
  LIBS pedis_pipeline LABEL data)

# Benchmark: girthOfSection on a 200k-triangle foot; run build/tests/bench_girth by hand.
add_executable(bench_girth measurement/bench_girth.cpp)
target_link_libraries(bench_girth PRIVATE pedis_simulators)
target_include_directories(bench_girth PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_girth PRIVATE PEDIS_SHARED_DATA="${PEDIS_SHARED_DATA}")
pedis_vtk_autoinit(bench_girth)
# The foot review: definitions, recomputation from moved landmarks, overrides, session files.
pedis_add_test(test_foot_review SOURCES measurement/test_foot_review.cpp LIBS pedis_pipeline LABEL unit)
# Plausibility checks of every foot result (issue 19 part 6): each flag on constructed values,
# registration fits and meshes.
pedis_add_test(test_foot_quality SOURCES measurement/test_foot_quality.cpp LIBS pedis_pipeline LABEL unit)
