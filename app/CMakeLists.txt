find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

# The commands, shared by the command line and its two renderers.
add_library(iastudio_cli_commands OBJECT cli_main.cpp cli_commands.cpp settings_options.cpp)
target_link_libraries(iastudio_cli_commands PUBLIC iastudio_engine CLI11::CLI11
                                                   nlohmann_json::nlohmann_json)
iastudio_warnings(iastudio_cli_commands)

# The command line: engine only. `render` is handed to a renderer beside it, so no other command
# loads VTK, OSMesa or GL.
add_executable(iastudio-cli cli_render_handoff.cpp)
target_link_libraries(iastudio-cli PRIVATE iastudio_cli_commands)
iastudio_warnings(iastudio-cli)

# The same commands rendering with OSMesa in-process: OSMesa is linked first (its gl* symbols
# must win over glvnd's) and the glXGetProcAddress shim is compiled into it.
add_executable(iastudio-render cli_render.cpp)
target_link_libraries(iastudio-render PRIVATE iastudio_osmesa_shim iastudio_osmesa iastudio_scene
                                              iastudio_cli_commands)
iastudio_warnings(iastudio-render)

# The same commands bound to the system's GL dispatch (--backend egl|glx).
add_executable(iastudio-render-gl cli_render.cpp)
target_compile_definitions(iastudio-render-gl PRIVATE IASTUDIO_GLVND_RENDERER)
target_link_libraries(iastudio-render-gl PRIVATE iastudio_scene iastudio_cli_commands)
iastudio_warnings(iastudio-render-gl)
# iastudio-cli hands render to these: build them with it.
add_dependencies(iastudio-cli iastudio-render iastudio-render-gl)

if(IASTUDIO_BUILD_GUI)
  add_executable(iastudio gui_main.cpp)
  target_link_libraries(iastudio PRIVATE iastudio_ui)
  iastudio_warnings(iastudio)
endif()
