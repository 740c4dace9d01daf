# ui/scene: VTK scene building and offscreen rendering (no Qt) - used by the GUI and the CLI.
# ui/widgets: the Qt6 GUI over the engine and the scene.
# Debian's VTK Qt modules are built against Qt5: never name them here (see platform notes).
set(IASTUDIO_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType RenderingAnnotation RenderingLabel
  IOImage ImagingCore TestingRendering glew)
find_package(VTK REQUIRED COMPONENTS ${IASTUDIO_VTK_COMPONENTS})
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)
list(TRANSFORM IASTUDIO_VTK_COMPONENTS PREPEND "VTK::" OUTPUT_VARIABLE IASTUDIO_VTK_TARGETS)

add_library(iastudio_scene STATIC
  scene/camera_view.cpp
  scene/count_labels.cpp
  scene/label_layer.cpp
  scene/polyline_point.cpp
  scene/screen_occupancy.cpp
  scene/scene_polydata.cpp
  scene/model_scene.cpp
  scene/static_layer_pass.cpp
  scene/shader_warm_up.cpp
  scene/headless_render_window.cpp
  scene/egl_context.cpp
  scene/offscreen_render.cpp
  scene/image_compare.cpp
  scene/framebuffer_blit.cpp
  scene/surface_overlay.cpp
  scene/sweep_overlay.cpp
  scene/legend_panel.cpp
  scene/marker_actors.cpp
)
target_include_directories(iastudio_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene)
target_link_libraries(iastudio_scene PUBLIC iastudio_engine_with_geometry ${IASTUDIO_VTK_TARGETS}
                                            OpenGL::EGL)
vtk_module_autoinit(TARGETS iastudio_scene MODULES ${IASTUDIO_VTK_TARGETS})
iastudio_warnings(iastudio_scene)

# OSMesa context + the glXGetProcAddress shim. Link it first into an executable (its gl*
# symbols must win over glvnd's) and never into the GUI.
add_library(iastudio_osmesa STATIC scene/osmesa_context.cpp)
target_link_libraries(iastudio_osmesa PUBLIC ${OSMESA_LIBRARY} iastudio_scene ${CMAKE_DL_LIBS})
iastudio_warnings(iastudio_osmesa)
add_library(iastudio_osmesa_shim INTERFACE)
target_sources(iastudio_osmesa_shim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/scene/osmesa_glx_shim.cpp)
target_link_libraries(iastudio_osmesa_shim INTERFACE iastudio_osmesa)
# As a link option it precedes every library on the command line: the first DT_NEEDED entry.
target_link_options(iastudio_osmesa_shim INTERFACE "LINKER:--no-as-needed" ${OSMESA_LIBRARY})

if(IASTUDIO_BUILD_GUI)
  add_subdirectory(widgets)
endif()
