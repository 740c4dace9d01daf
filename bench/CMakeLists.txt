# Benchmarks: separate programs, run by hand; their results live beside them as Markdown.
find_package(CLI11 CONFIG REQUIRED)

# Seeded problem generators, shared by the solver benchmark and the tests.
add_library(iastudio_generators STATIC generators/problem_generators.cpp)
target_include_directories(iastudio_generators PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iastudio_generators PUBLIC iastudio_engine)
iastudio_warnings(iastudio_generators)

add_executable(iastudio-bench-sweep bench_sweep.cpp)
target_link_libraries(iastudio-bench-sweep PRIVATE iastudio_engine)
target_include_directories(iastudio-bench-sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
iastudio_warnings(iastudio-bench-sweep)

add_executable(iastudio-bench-solver bench_solver.cpp)
target_link_libraries(iastudio-bench-solver PRIVATE iastudio_generators CLI11::CLI11)
target_compile_definitions(iastudio-bench-solver PRIVATE
  IASTUDIO_BENCH_PROBLEMS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/problems")
iastudio_warnings(iastudio-bench-solver)

add_executable(iastudio-bench-goal-edit bench_goal_edit.cpp)
target_link_libraries(iastudio-bench-goal-edit PRIVATE iastudio_engine CLI11::CLI11)
target_include_directories(iastudio-bench-goal-edit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
iastudio_warnings(iastudio-bench-goal-edit)

add_executable(iastudio-bench-real-files bench_real_files.cpp)
target_link_libraries(iastudio-bench-real-files PRIVATE iastudio_engine CLI11::CLI11)
target_include_directories(iastudio-bench-real-files PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
iastudio_warnings(iastudio-bench-real-files)

add_executable(iastudio-bench-robustness bench_robustness.cpp)
target_link_libraries(iastudio-bench-robustness PRIVATE CLI11::CLI11)
target_compile_definitions(iastudio-bench-robustness PRIVATE
  IASTUDIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
iastudio_warnings(iastudio-bench-robustness)

# The GUI's live loop headless: the real scene drawn by OSMesa (linked first, as in the CLI's
# renderer).
add_executable(iastudio-bench-live bench_live.cpp)
target_link_libraries(iastudio-bench-live PRIVATE iastudio_osmesa_shim iastudio_osmesa
                                                  iastudio_scene CLI11::CLI11)
target_include_directories(iastudio-bench-live PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
iastudio_warnings(iastudio-bench-live)
