# Benchmarks (not tests): they print figures. Run them by hand from build/tests/.
# Dragging a landmark on a 200k-triangle foot: time of each recomputation (issue #6: < 50 ms).
add_executable(bench_landmark_edit bench/bench_landmark_edit.cpp)
target_link_libraries(bench_landmark_edit PRIVATE pedis_pipeline)
target_include_directories(bench_landmark_edit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_landmark_edit PRIVATE PEDIS_SHARED_DATA="${PEDIS_SHARED_DATA}")
pedis_vtk_autoinit(bench_landmark_edit)
