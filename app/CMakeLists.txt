find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

# The command line. It renders with OSMesa in-process, so OSMesa is linked first (its gl*
# symbols must win over glvnd's) and the glXGetProcAddress shim is compiled into it.
add_executable(iastudio-cli cli_main.cpp cli_commands.cpp settings_options.cpp)
target_link_libraries(iastudio-cli PRIVATE iastudio_osmesa_shim iastudio_osmesa iastudio_scene
                                           iastudio_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
iastudio_warnings(iastudio-cli)

# Same commands bound to the system's GL dispatch: iastudio-cli hands --backend egl|glx to it.
add_executable(iastudio-render-gl cli_main.cpp cli_commands.cpp settings_options.cpp)
target_compile_definitions(iastudio-render-gl PRIVATE IASTUDIO_GLVND_RENDERER)
target_link_libraries(iastudio-render-gl PRIVATE iastudio_scene iastudio_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
iastudio_warnings(iastudio-render-gl)

if(IASTUDIO_BUILD_GUI)
  add_executable(iastudio gui_main.cpp)
  target_link_libraries(iastudio PRIVATE iastudio_ui)
  iastudio_warnings(iastudio)
endif()
