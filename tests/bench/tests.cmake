# Benchmarks (not tests): they print figures. Run them by hand from build/tests/.
# Dragging a landmark on a 200k-triangle foot: time of each recomputation (issue #6: < 50 ms).
add_executable(bench_landmark_edit bench/bench_landmark_edit.cpp)
target_link_libraries(bench_landmark_edit PRIVATE pedis_simulators)
target_include_directories(bench_landmark_edit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_landmark_edit PRIVATE PEDIS_SHARED_DATA="${PEDIS_SHARED_DATA}")
pedis_vtk_autoinit(bench_landmark_edit)
# Two 4000 x 3000 simulated photos to wound.json, stage by stage, against COLMAP 3.8 on the same
# pair (issue #8: < 5 s); COLMAP skipped when not installed.
add_executable(bench_wound bench/bench_wound.cpp)
target_link_libraries(bench_wound PRIVATE pedis_simulators)
target_include_directories(bench_wound PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
pedis_vtk_autoinit(bench_wound)
# The wound network on one 512 px photo (issue #21: < 1.5 s per photo): prints the time per call
# and per segmentWound with the network's sidecar size and flips.
add_executable(bench_woundnet bench/bench_woundnet.cpp)
target_link_libraries(bench_woundnet PRIVATE pedis_segmentation)
target_include_directories(bench_woundnet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_woundnet PRIVATE PEDIS_SHARED_DATA="${PEDIS_SHARED_DATA}")
