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
# The global step of the registration from rough poses per view, and registerFeet with it on and
# off, on 8 simulated views with poses off by 10-30 mm and 3-10 degrees (issue 19 part 3).
add_executable(bench_global_registration bench/bench_global_registration.cpp)
target_link_libraries(bench_global_registration PRIVATE pedis_simulators)
target_include_directories(bench_global_registration PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
pedis_vtk_autoinit(bench_global_registration)
# pedis-cli's peak memory (ru_maxrss of the child) reading clouds of 1-10 M points, extrapolated
# to the 50 M-point limit (issue 18 part 5); --points N for other sizes.
add_executable(bench_peak_memory bench/bench_peak_memory.cpp)
target_link_libraries(bench_peak_memory PRIVATE Qt6::Core)
target_compile_definitions(bench_peak_memory PRIVATE PEDIS_CLI="$<TARGET_FILE:pedis-cli>")
add_dependencies(bench_peak_memory pedis-cli)
# The wound network on one 512 px photo (issue #21: < 1.5 s per photo): prints the time per call
# and per segmentWound with the network's sidecar size and flips.
add_executable(bench_woundnet bench/bench_woundnet.cpp)
target_link_libraries(bench_woundnet PRIVATE pedis_segmentation)
target_include_directories(bench_woundnet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bench_woundnet PRIVATE PEDIS_SHARED_DATA="${PEDIS_SHARED_DATA}")
