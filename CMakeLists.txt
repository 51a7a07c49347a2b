cmake_minimum_required(VERSION 3.25)
# C is enabled too: Debian's VTK config needs it (VTK::mpi links MPI::MPI_C).
project(pedis VERSION 0.1.0 DESCRIPTION "Foot scanning and skin-ulcer review workstation"
        HOMEPAGE_URL "https://example.invalid/pedis" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
include(GNUInstallDirs)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets PrintSupport Sql Charts Test LinguistTools)
# Only modules with no Qt5 dependency (never GUISupportQt: it is built for Qt5).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonColor CommonTransforms
  FiltersCore FiltersGeneral FiltersSources FiltersModeling FiltersGeometry
  IOGeometry IOPLY IOImage IOXML
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
  InteractionStyle InteractionWidgets ImagingHybrid)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# PCL and OpenCV: only the components without Qt5 (no pcl_visualization, no opencv_highgui).
find_package(PCL 1.12 REQUIRED COMPONENTS common filters kdtree search features surface
  registration sample_consensus segmentation octree io)
# PCL's imported targets carry all of PCL's VTK modules in their link interface, GUISupportQt
# (Qt5) among them. Link PCL's own shared libraries instead (none of them loads Qt5).
add_library(pedis_pcl INTERFACE)
foreach(_c COMMON FILTERS KDTREE SEARCH FEATURES SURFACE REGISTRATION SAMPLE_CONSENSUS SEGMENTATION OCTREE IO)
  target_link_libraries(pedis_pcl INTERFACE ${PCL_${_c}_LIBRARY})
endforeach()
target_include_directories(pedis_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(pedis_pcl INTERFACE ${FLANN_LIBRARIES} Eigen3::Eigen)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
# nanoflann (header-only, Debian libnanoflann-dev): the k-d tree behind geometry::PointIndex.
find_path(PEDIS_NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(NOT PEDIS_NANOFLANN_INCLUDE_DIR)
  message(FATAL_ERROR "nanoflann.hpp not found: install Debian's libnanoflann-dev (make deps)")
endif()
# Bundle adjustment of the wound photos (Debian libceres-dev 2.1; glog, gflags, SuiteSparse, no Qt);
# private to pipeline/wound's .cpp files.
find_package(Ceres 2.1 REQUIRED)
# DICOM export of wound photos (Debian libdcmtk-dev); its headers stay in io/export's .cpp files.
find_package(DCMTK REQUIRED CONFIG)

# Bound library-internal threading: the pipeline's QThreadPool owns the cores.
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

enable_testing()
add_subdirectory(pipeline)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(translations)
add_subdirectory(tests)
add_subdirectory(packaging)

message(STATUS "Pedis ${PROJECT_VERSION} configuration summary")
message(STATUS "  Qt ${Qt6_VERSION}, VTK ${VTK_VERSION}, PCL ${PCL_VERSION}, OpenCV ${OpenCV_VERSION}, Eigen ${Eigen3_VERSION}")
message(STATUS "  Headless rendering: OSMesa ${OSMESA_VERSION}")
get_property(_found GLOBAL PROPERTY PEDIS_DEVICE_BACKENDS)
get_property(_missing GLOBAL PROPERTY PEDIS_DEVICE_BACKENDS_MISSING)
list(PREPEND _found "simulated RGB-D and colour rigs")
list(JOIN _found ", " _found)
list(JOIN _missing ", " _missing)
message(STATUS "  Camera devices found: ${_found}")
message(STATUS "  Camera devices not built: ${_missing}")
