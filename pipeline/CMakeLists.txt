# The algorithm libraries: one static library per domain folder (sources globbed), all linked
# through the interface target pedis_pipeline. QtCore only (never QtGui/QtWidgets).
# Heavy third-party headers (PCL, OpenCV) stay private to each folder's .cpp files.

# pedis_add_domain(NAME folder [RECURSE] [DEPENDS pedis_x ...] [PRIVATE_LIBS ...])
# One library per top folder of pipeline/; RECURSE takes its method subfolders too
# (calibration/tower, reconstruction/rgbd, ...). The folder is the first word of its stages' names
# (tools/checks/layout.py, CTest pipeline_layout).
function(pedis_add_domain name folder)
  cmake_parse_arguments(D "RECURSE" "" "DEPENDS;PRIVATE_LIBS" ${ARGN})
  if(D_RECURSE)
    file(GLOB_RECURSE _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  else()
    file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  endif()
  add_library(${name} STATIC ${_sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Qt6::Core Eigen3::Eigen ${D_DEPENDS} PRIVATE ${D_PRIVATE_LIBS})
  target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(${name} PUBLIC PEDIS_VERSION="${PROJECT_VERSION}")
endfunction()

set(PEDIS_VTK_PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::FiltersSources
  VTK::IOGeometry VTK::IOPLY VTK::IOImage VTK::ImagingCore VTK::RenderingCore)
set(PEDIS_PCL_PRIVATE pedis_pcl)

# --- The methods (production libraries). None of them includes simulation/ (CTest
# pipeline_layout) or links a simulator.
pedis_add_domain(pedis_core core PRIVATE_LIBS pedis_pcl ${OpenCV_LIBS} VTK::CommonCore)
pedis_add_domain(pedis_geometry geometry DEPENDS pedis_core PRIVATE_LIBS ${OpenCV_LIBS} opencv_calib3d)
target_include_directories(pedis_geometry SYSTEM PRIVATE ${PEDIS_NANOFLANN_INCLUDE_DIR})
pedis_add_domain(pedis_render render DEPENDS pedis_geometry VTK::CommonCore VTK::CommonDataModel
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE})
# The OSMesa renderer is its own library (pedis_offscreen below), not part of pedis_render.
get_target_property(_render_sources pedis_render SOURCES)
list(FILTER _render_sources EXCLUDE REGEX "OffscreenRenderer\\.cpp$")
set_target_properties(pedis_render PROPERTIES SOURCES "${_render_sources}")
# io/formats: the hand-written PLY/PCD/STL/OBJ parsers (issues 18 and 19), std + Eigen only so
# that the libFuzzer harnesses of tests/fuzz link them alone.
option(PEDIS_FUZZ "Build tests/fuzz as libFuzzer fuzzers (clang; -fsanitize=fuzzer,address,undefined)" OFF)
file(GLOB _formats_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/formats/*.cpp)
add_library(pedis_formats STATIC ${_formats_sources})
target_include_directories(pedis_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_formats PUBLIC Eigen3::Eigen)
set_target_properties(pedis_formats PROPERTIES AUTOMOC OFF AUTORCC OFF)  # no Qt
if(PEDIS_FUZZ)
  target_compile_options(pedis_formats PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(pedis_formats INTERFACE -fsanitize=address,undefined)  # its other users link too
endif()
pedis_add_domain(pedis_io io DEPENDS pedis_render pedis_formats PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${PEDIS_PCL_PRIVATE} ${OpenCV_LIBS})
pedis_add_domain(pedis_measurement measurement DEPENDS pedis_io
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${PEDIS_PCL_PRIVATE} ${OpenCV_LIBS})
pedis_add_domain(pedis_surface surface DEPENDS pedis_io pedis_measurement
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${PEDIS_PCL_PRIVATE} VTK::ImagingHybrid)
pedis_add_domain(pedis_acquisition acquisition DEPENDS pedis_io PRIVATE_LIBS ${OpenCV_LIBS})
# Real depth cameras behind acquisition::FrameSource, each only when its library is found.
# OpenNI2 (Debian libopenni2-dev): pedis_openni2, linked by the GUI (no hardware test).
find_path(PEDIS_OPENNI2_INCLUDE_DIR OpenNI.h PATH_SUFFIXES openni2)
find_library(PEDIS_OPENNI2_LIBRARY OpenNI2)
if(PEDIS_OPENNI2_INCLUDE_DIR AND PEDIS_OPENNI2_LIBRARY)
  pedis_add_domain(pedis_openni2 acquisition/openni2 DEPENDS pedis_acquisition PRIVATE_LIBS ${PEDIS_OPENNI2_LIBRARY})
  target_include_directories(pedis_openni2 SYSTEM PRIVATE ${PEDIS_OPENNI2_INCLUDE_DIR})
  target_compile_definitions(pedis_openni2 PUBLIC PEDIS_HAVE_OPENNI2)
  set_property(GLOBAL APPEND PROPERTY PEDIS_DEVICE_BACKENDS "OpenNI2 (${PEDIS_OPENNI2_LIBRARY})")
else()
  set_property(GLOBAL APPEND PROPERTY PEDIS_DEVICE_BACKENDS_MISSING "OpenNI2 (install libopenni2-dev)")
endif()
# librealsense2 is not in Debian 12: detected only; no adapter is built yet.
find_package(realsense2 QUIET)
if(realsense2_FOUND)
  set_property(GLOBAL APPEND PROPERTY PEDIS_DEVICE_BACKENDS_MISSING
    "librealsense2 ${realsense2_VERSION} found, but no adapter is built yet")
else()
  set_property(GLOBAL APPEND PROPERTY PEDIS_DEVICE_BACKENDS_MISSING "librealsense2 (not in Debian 12)")
endif()
# HSI background segmentation (line-grid document), the wound segmentation and tissue classes
# (ulcer document, Wound Viewer; opencv_dnn runs resources/wound/fuseg_unet.onnx).
pedis_add_domain(pedis_segmentation segmentation RECURSE DEPENDS pedis_io
  PRIVATE_LIBS ${OpenCV_LIBS} opencv_ml opencv_dnn)
# Wound document: two-view reconstruction, ArUco scale, meshing, 3D measurements (wound.*).
pedis_add_domain(pedis_wound wound DEPENDS pedis_acquisition pedis_surface pedis_segmentation
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${PEDIS_PCL_PRIVATE} ${OpenCV_LIBS} opencv_calib3d
  opencv_features2d opencv_video opencv_aruco Ceres::ceres)
# tower/ (RGB-D), linegrid/ (colour), chessboard/ (wound camera), the rig calibration workflow and
# the calibration.apply stage. The chessboard calibration writes the wound document's camera data.
pedis_add_domain(pedis_calibration calibration RECURSE DEPENDS pedis_acquisition pedis_wound
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${OpenCV_LIBS} opencv_calib3d)
# rgbd/ (RGB-D document: depth to clouds, reflections, registration) and colour/ (line-grid
# document: visual hull, fusion with the RGB-D clouds, surface IoU).
pedis_add_domain(pedis_reconstruction reconstruction RECURSE DEPENDS pedis_acquisition pedis_surface
  pedis_calibration pedis_segmentation
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${PEDIS_PCL_PRIVATE} ${OpenCV_LIBS} opencv_calib3d VTK::ImagingHybrid)
# Reports' and exports' data (io/export): a session's record, CSV/JSON/FHIR, DICOM (DCMTK private).
pedis_add_domain(pedis_export io/export DEPENDS pedis_io pedis_measurement
  PRIVATE_LIBS DCMTK::dcmdata)
pedis_add_domain(pedis_workflows workflows DEPENDS pedis_surface pedis_acquisition pedis_reconstruction
  pedis_calibration pedis_wound pedis_segmentation
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${OpenCV_LIBS} opencv_calib3d)

# Patient records and follow-up queries (QtCore + QtSql only; SQLite and PostgreSQL drivers).
# Not part of pedis_pipeline: linked by its users (pedis-cli, the widgets, the records tests).
pedis_add_domain(pedis_records records DEPENDS pedis_core Qt6::Sql)

add_library(pedis_pipeline INTERFACE)
target_link_libraries(pedis_pipeline INTERFACE pedis_workflows pedis_export pedis_wound
  pedis_segmentation pedis_reconstruction pedis_calibration pedis_surface pedis_measurement
  pedis_acquisition pedis_io pedis_render pedis_geometry pedis_core)

# --- The simulator: a leaf. Only the tests, `pedis-cli simulate`, the GUI's simulated rigs and
# `make run` link it (pedis_simulators).
pedis_add_domain(pedis_simulation simulation DEPENDS pedis_io pedis_measurement pedis_calibration
  pedis_segmentation PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${PEDIS_PCL_PRIVATE} ${OpenCV_LIBS})
pedis_add_domain(pedis_sim_colour simulation/colour DEPENDS pedis_simulation pedis_acquisition
  pedis_reconstruction PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${OpenCV_LIBS})
pedis_add_domain(pedis_sim_wound simulation/wound DEPENDS pedis_simulation
  PRIVATE_LIBS ${PEDIS_VTK_PRIVATE} ${OpenCV_LIBS} opencv_aruco)
pedis_add_domain(pedis_sim_sources simulation/sources DEPENDS pedis_acquisition pedis_simulation
  pedis_sim_colour pedis_sim_wound PRIVATE_LIBS ${OpenCV_LIBS})
add_library(pedis_simulators INTERFACE)
target_link_libraries(pedis_simulators INTERFACE pedis_sim_sources pedis_sim_colour pedis_sim_wound
  pedis_simulation pedis_pipeline)

# The pipeline must never pull in Qt's GUI modules, and no method links a simulator.
set(_pedis_methods pedis_core pedis_geometry pedis_render pedis_io pedis_measurement pedis_surface
  pedis_acquisition pedis_segmentation pedis_wound pedis_calibration pedis_reconstruction
  pedis_export pedis_workflows pedis_records pedis_openni2)
foreach(_t ${_pedis_methods} pedis_simulation pedis_sim_colour pedis_sim_wound pedis_sim_sources)
  if(NOT TARGET ${_t})
    continue()
  endif()
  get_target_property(_libs ${_t} LINK_LIBRARIES)
  foreach(_lib IN LISTS _libs)
    if(_lib MATCHES "Qt6::(Gui|Widgets|OpenGL)|GUISupportQt|opencv_highgui|pcl_visualization")
      message(FATAL_ERROR "${_t} must not link ${_lib}")
    endif()
    if(_t IN_LIST _pedis_methods AND _lib MATCHES "^pedis_sim")
      message(FATAL_ERROR "${_t} must not link the simulator (${_lib}): the simulator is a leaf")
    endif()
  endforeach()
endforeach()

# pedis_offscreen: headless rendering through OSMesa. Only for executables without a GLX window
# (pedis-cli, render tests); use pedis_link_offscreen() so that OSMesa comes first and the
# glXGetProcAddress override is exported.
add_library(pedis_offscreen STATIC render/OffscreenRenderer.cpp)
target_link_libraries(pedis_offscreen PUBLIC PkgConfig::OSMESA pedis_render pedis_io
  VTK::RenderingOpenGL2 VTK::RenderingCore ${CMAKE_DL_LIBS})

# Registers VTK's OpenGL, interaction and font factories in an executable that renders.
function(pedis_vtk_autoinit target)
  set(_modules VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
  target_link_libraries(${target} PRIVATE ${_modules})
  vtk_module_autoinit(TARGETS ${target} MODULES ${_modules})
endfunction()

function(pedis_link_offscreen target)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  # OSMesa first: its GL entry points must win over libGL's in the global symbol scope.
  target_link_libraries(${target} PRIVATE PkgConfig::OSMESA pedis_offscreen)
  pedis_vtk_autoinit(${target})
endfunction()
