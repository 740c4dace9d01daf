# The engine: topology, import, examples, constraints, the sweep graph and the solver.
# No Qt, no VTK. OpenCASCADE stays PRIVATE and out of the public headers.
find_package(OpenCASCADE CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Boost REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian ships lp_solve as static libraries only; the PIC one links into anything.
find_library(LPSOLVE_LIBRARY NAMES liblpsolve55_pic.a lpsolve55_pic REQUIRED)
find_library(COLAMD_LIBRARY NAMES colamd REQUIRED)  # header-only Boost.Geometry, for projected overlaps
# SuiteSparse's CHOLMOD (libsuitesparse-dev, which liblpsolve55-dev pulls in): the relaxation's
# supernodal factorisation (solve/relaxation_point.cpp).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY NAMES cholmod REQUIRED)

# One folder per pipeline stage (docs/ARCHITECTURE.md): geometry -> surface -> sweep ->
# constraints -> solve, with io (file formats) and common (small shared pieces) beside them.
add_library(iastudio_engine_core SHARED
  src/common/ratio.cpp
  src/common/sense.cpp
  src/geometry/geometry_module.cpp
  src/geometry/model.cpp
  src/surface/scheme.cpp
  src/surface/scheme_rows.cpp
  src/surface/submap_overlap.cpp
  src/surface/submap_soundness.cpp
  src/surface/surface_analysis.cpp
  src/surface/vertex_type.cpp
  src/sweep/blind_holes.cpp
  src/sweep/cycle_rows.cpp
  src/sweep/linking_orientation.cpp
  src/sweep/linking_sets.cpp
  src/sweep/path_rows.cpp
  src/sweep/path_search.cpp
  src/sweep/projected_overlap.cpp
  src/sweep/super_vertices.cpp
  src/sweep/surface_groups.cpp
  src/sweep/sweep_designation.cpp
  src/sweep/sweep_graph.cpp
  src/sweep/volume_sweep.cpp
  src/constraints/constraint_row.cpp
  src/constraints/constraint_system.cpp
  src/constraints/curve_goals.cpp
  src/constraints/reduction.cpp
  src/constraints/settings.cpp
  src/constraints/user_constraint.cpp
  src/solve/component_solver.cpp
  src/solve/counted_levels.cpp
  src/solve/curve_limits.cpp
  src/solve/domain_propagation.cpp
  src/solve/equality_elimination.cpp
  src/solve/feasibility_dive.cpp
  src/solve/feasibility_jump.cpp
  src/solve/goal_ratios.cpp
  src/solve/goalless_bounds.cpp
  src/solve/ilp.cpp
  src/solve/infeasibility.cpp
  src/solve/level_bound.cpp
  src/solve/level_search.cpp
  src/solve/least_squares_hints.cpp
  src/solve/local_box_search.cpp
  src/solve/relaxation_dive.cpp
  src/solve/relaxation_point.cpp
  src/solve/lexicographic_search.cpp
  src/solve/lp_feasibility.cpp
  src/solve/model_problem.cpp
  src/solve/model_solve.cpp
  src/solve/neighbourhood_search.cpp
  src/solve/join_cycles.cpp
  src/solve/parity_join.cpp
  src/solve/parity_lift.cpp
  src/solve/parity_lift_dive.cpp
  src/solve/presolve.cpp
  src/solve/ratio_histogram.cpp
  src/solve/problem.cpp
  src/solve/refutation.cpp
  src/solve/row_components.cpp
  src/solve/solve_cache.cpp
  src/solve/solver.cpp
  src/solve/strong_branching.cpp
  src/io/constraint_json.cpp
  src/io/export.cpp
  src/io/gmsh_check.cpp
  src/io/html_report.cpp
  src/io/files.cpp
  src/io/model_json.cpp
  src/io/problem_json.cpp
  src/io/project.cpp
  src/io/solve_report.cpp
)
target_include_directories(iastudio_engine_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(iastudio_engine_core SYSTEM PRIVATE ${Boost_INCLUDE_DIRS}
                                                               ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(iastudio_engine_core
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB Eigen3::Eigen
          ${LPSOLVE_LIBRARY} ${COLAMD_LIBRARY} ${CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS} m)
# Calls inside the library bind to its own definitions (no interposition: the same code as when
# it was linked statically, direct calls instead of the PLT).
target_compile_options(iastudio_engine_core PRIVATE -fno-semantic-interposition)
target_link_options(iastudio_engine_core PRIVATE LINKER:-Bsymbolic-functions)
set_target_properties(iastudio_engine_core PROPERTIES OUTPUT_NAME iastudio_engine)
iastudio_warnings(iastudio_engine_core)

# The OpenCASCADE half (src/geometry/geometry_module.h): a library of its own, opened by the
# engine on first use, so that a process that never touches geometry never loads OpenCASCADE
# (30-40 ms of dynamic linking per process start).
set(IASTUDIO_OCCT_LIBRARIES TKernel TKMath TKG3d TKBRep TKGeomBase TKGeomAlgo TKTopAlgo TKPrim
                            TKBO TKMesh TKShHealing TKXSBase TKSTEP)
add_library(iastudio_geometry SHARED
  src/geometry/examples.cpp
  src/geometry/display_mesh.cpp
  src/geometry/geometry_module_table.cpp
  src/geometry/model_builder.cpp
  src/geometry/merge.cpp
  src/geometry/model_io.cpp
  src/geometry/step_healing.cpp
)
target_include_directories(iastudio_geometry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(iastudio_geometry SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(iastudio_geometry
  PUBLIC iastudio_engine_core
  PRIVATE ${IASTUDIO_OCCT_LIBRARIES} ZLIB::ZLIB)
target_compile_options(iastudio_geometry PRIVATE -fno-semantic-interposition)
iastudio_warnings(iastudio_geometry)

# What the rest of the project links: the engine, with the geometry library built beside it.
add_library(iastudio_engine INTERFACE)
target_link_libraries(iastudio_engine INTERFACE iastudio_engine_core)
add_dependencies(iastudio_engine iastudio_geometry)

# Programs that always make models (the GUI, the renderers) load the geometry library at start
# instead, in link order (kept though nothing names its symbols). A library opened later has
# every library loaded at start searched before its own for each of OpenCASCADE's 67,000 symbol
# lookups: behind Qt's and VTK's hundred libraries that made `render example:l-block` 166 -> 199 ms.
# The engine's first geometry call then opens the library already loaded (bench/results-startup.md).
set(CMAKE_LINK_LIBRARY_USING_NO_AS_NEEDED
    "LINKER:--push-state,--no-as-needed" "<LINK_ITEM>" "LINKER:--pop-state" PARENT_SCOPE)
set(CMAKE_LINK_LIBRARY_USING_NO_AS_NEEDED_SUPPORTED TRUE PARENT_SCOPE)
add_library(iastudio_engine_with_geometry INTERFACE)
# OpenCASCADE's own libraries by file (their targets link one another, which LINK_LIBRARY refuses).
list(TRANSFORM IASTUDIO_OCCT_LIBRARIES REPLACE "(.+)" "$<TARGET_LINKER_FILE:\\1>"
     OUTPUT_VARIABLE occt_files)
list(JOIN occt_files "," occt_files)
target_link_libraries(iastudio_engine_with_geometry
  INTERFACE "$<LINK_LIBRARY:NO_AS_NEEDED,iastudio_geometry,${occt_files}>" iastudio_engine)
