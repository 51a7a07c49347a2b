# pedis_widgets: Qt widgets only, no algorithms (those live in pedis_pipeline).
add_library(pedis_widgets STATIC VtkView.cpp StageListView.cpp MeasurementTable.cpp OptionsForm.cpp)
target_include_directories(pedis_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pedis_widgets
  PUBLIC Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL pedis_pipeline
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
          VTK::FiltersSources VTK::FiltersCore VTK::CommonColor)
