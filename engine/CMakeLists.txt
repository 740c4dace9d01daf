# The engine: topology, import, examples and (later) constraints and the solver.
# No Qt, no VTK. OpenCASCADE stays PRIVATE and out of the public headers.
find_package(OpenCASCADE CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Boost REQUIRED)
# Debian ships lp_solve as static libraries only; the PIC one links into anything.
find_library(LPSOLVE_LIBRARY NAMES liblpsolve55_pic.a lpsolve55_pic REQUIRED)
find_library(COLAMD_LIBRARY NAMES colamd REQUIRED)  # header-only Boost.Geometry, for projected overlaps

add_library(iastudio_engine STATIC
  src/model.cpp
  src/model_builder.cpp
  src/model_io.cpp
  src/model_json.cpp
  src/examples.cpp
  src/vertex_type.cpp
  src/scheme.cpp
  src/settings.cpp
  src/constraint.cpp
  src/surface_analysis.cpp
  src/constraint_system.cpp
  src/constraint_json.cpp
  src/reduction.cpp
  src/sweep.cpp
  src/sweep_orientation.cpp
  src/sweep_designation.cpp
  src/sweep_projection.cpp
  src/problem.cpp
  src/project.cpp
  src/ilp.cpp
  src/parity_join.cpp
  src/refutation.cpp
  src/solve_cache.cpp
  src/solver.cpp
  src/model_solve.cpp
  src/export.cpp
)
target_include_directories(iastudio_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(iastudio_engine SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
target_link_libraries(iastudio_engine
  PRIVATE TKernel TKMath TKG3d TKBRep TKGeomBase TKGeomAlgo TKTopAlgo TKPrim TKBO TKMesh
          TKShHealing TKXSBase TKSTEP nlohmann_json::nlohmann_json ZLIB::ZLIB
          ${LPSOLVE_LIBRARY} ${COLAMD_LIBRARY} ${CMAKE_DL_LIBS} m)
set_target_properties(iastudio_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
iastudio_warnings(iastudio_engine)
