find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent)

add_library(iastudio_ui STATIC
  vtk_view_widget.cpp
  model_tree.cpp
  properties_panel.cpp
  main_window.cpp
  main_window_files.cpp
  main_window_volumes.cpp
  main_window_sizes.cpp
  main_window_curves.cpp
  main_window_quality.cpp
  main_window_sweeps.cpp
  main_window_help.cpp
  main_window_menus.cpp
  help_pages.cpp
  edit_names.cpp
  ratio_histogram.cpp
  model_session.cpp
  surface_panel.cpp
  curve_panel.cpp
  curve_table.cpp
  message_detail.cpp
  message_panel.cpp
  constraints_panel.cpp
  vtk_surface_format.cpp
  solve_runner.cpp
  solve_indicator.cpp
  save_dialog.cpp
  field_undo_router.cpp
)
set_target_properties(iastudio_ui PROPERTIES AUTOMOC ON)
target_compile_definitions(iastudio_ui PRIVATE IASTUDIO_VERSION="${PROJECT_VERSION}")
target_include_directories(iastudio_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iastudio_ui PUBLIC iastudio_scene Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent)
iastudio_warnings(iastudio_ui)
