# QtTest suites registered with CTest. Labels: unit, integration, gui (xvfb-run), render (no
# display at all), data (needs ../shared/data; skips when absent).
find_program(XVFB_RUN xvfb-run REQUIRED)
set(PEDIS_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Third-party test data")

# pedis_add_test(NAME SOURCES ... LIBS ... LABEL unit|integration|gui|render|data [OFFSCREEN])
function(pedis_add_test name)
  cmake_parse_arguments(T "OFFSCREEN" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS} pedis_simulators)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    PEDIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PEDIS_SHARED_DATA="${PEDIS_SHARED_DATA}"
    PEDIS_CLI="$<TARGET_FILE:pedis-cli>")
  if(T_OFFSCREEN)
    pedis_link_offscreen(${name})
  else()
    pedis_vtk_autoinit(${name})
  endif()
  if(T_LABEL STREQUAL "gui")
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM_PLUGIN_PATH=;HOME=${CMAKE_CURRENT_BINARY_DIR}/home-${name};XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home-${name}/.config")
  if(T_LABEL STREQUAL "render")
    # Prove that no display is needed.
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT_MODIFICATION
      "DISPLAY=unset:" "WAYLAND_DISPLAY=unset:")
  endif()
endfunction()

# Each area lists its suites in tests/<area>/tests.cmake.
file(GLOB _pedis_test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(_list IN LISTS _pedis_test_lists)
  include(${_list})
endforeach()

# No built binary may load Qt5 (VTK's Qt module, opencv_highgui and pcl_visualization do).
add_test(NAME no_qt5_in_binaries
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.sh
    $<TARGET_FILE:pedis> $<TARGET_FILE:pedis-cli> $<TARGET_FILE:test_vtkview>
    $<TARGET_FILE:test_mainwindow> $<TARGET_FILE:test_offscreen> $<TARGET_FILE:test_report_gui>
    $<TARGET_FILE:test_acquisition_gui> $<TARGET_FILE:test_records_gui> $<TARGET_FILE:test_wound_capture_gui>)
set_tests_properties(no_qt5_in_binaries PROPERTIES LABELS unit)

# Every tr() string is translated in the French, Italian and Chinese catalogues (issue #6).
find_program(PEDIS_LUPDATE lupdate HINTS /usr/lib/qt6/bin ${QT6_INSTALL_PREFIX}/bin NO_DEFAULT_PATH)
if(NOT PEDIS_LUPDATE)
  find_program(PEDIS_LUPDATE lupdate REQUIRED)
endif()
add_test(NAME translations_complete
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.sh ${CMAKE_SOURCE_DIR} ${PEDIS_LUPDATE})
set_tests_properties(translations_complete PROPERTIES LABELS unit)

# `make package` gives an installable .deb with the desktop entry, metainfo, icon and dependencies.
add_test(NAME debian_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(debian_package PROPERTIES LABELS integration TIMEOUT 600 RUN_SERIAL ON)

# The layout rules (docs/architecture.md): folder = stage prefix; the simulator is a leaf. The
# second test breaks each rule in a scratch tree and expects the checker to report it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME pipeline_layout
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/checks/layout.py
    --root ${CMAKE_SOURCE_DIR} --cli $<TARGET_FILE:pedis-cli>)
add_test(NAME pipeline_layout_detects_breaches
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/checks/layout.py --self-test)
set_tests_properties(pipeline_layout pipeline_layout_detects_breaches PROPERTIES LABELS unit)
