find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCASCADE CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
include(GoogleTest)
include(RenderTest)

# --- engine suites: one folder per engine stage (engine/src/<stage>), one suite per file ---
add_executable(iastudio_engine_tests
  engine/common/deletion_filter_test.cpp
  engine/common/ratio_test.cpp
  engine/common/sense_test.cpp
  engine/common/union_find_test.cpp
  engine/geometry/display_mesh_test.cpp
  engine/geometry/merge_test.cpp
  engine/geometry/model_io_test.cpp
  engine/geometry/topology_test.cpp
  engine/surface/scheme_rows_test.cpp
  engine/surface/submap_overlap_test.cpp
  engine/surface/submap_soundness_test.cpp
  engine/surface/vertex_type_test.cpp
  engine/sweep/quad_faces_property_test.cpp
  engine/sweep/sweep_property_test.cpp
  engine/sweep/volume_sweep_test.cpp
  engine/constraints/constraint_system_test.cpp
  engine/constraints/curve_goals_test.cpp
  engine/constraints/reduction_test.cpp
  engine/constraints/settings_test.cpp
  engine/solve/domain_propagation_test.cpp
  engine/solve/equality_elimination_test.cpp
  engine/solve/feasibility_dive_test.cpp
  engine/solve/feasibility_jump_test.cpp
  engine/solve/goal_ratios_test.cpp
  engine/solve/join_cycles_test.cpp
  engine/solve/ilp_test.cpp
  engine/solve/strong_branching_test.cpp
  engine/solve/counted_levels_test.cpp
  engine/solve/parity_lift_test.cpp
  engine/solve/parity_lift_dive_test.cpp
  engine/solve/row_components_test.cpp
  engine/solve/curve_limits_test.cpp
  engine/solve/level_search_test.cpp
  engine/solve/local_box_search_test.cpp
  engine/solve/least_squares_hints_test.cpp
  engine/solve/relaxation_point_test.cpp
  engine/solve/lexicographic_search_test.cpp
  engine/solve/neighbourhood_search_test.cpp
  engine/solve/model_problem_test.cpp
  engine/solve/parity_join_test.cpp
  engine/solve/presolve_test.cpp
  engine/solve/rows_by_key_test.cpp
  engine/solve/refutation_test.cpp
  engine/solve/solve_cache_test.cpp
  engine/solve/solver_limits_test.cpp
  engine/solve/solver_test.cpp
  engine/solve/solver_threads_test.cpp
  engine/io/constraint_json_test.cpp
  engine/io/export_test.cpp
  engine/io/files_test.cpp
  engine/io/gmsh_export_test.cpp
  engine/io/html_report_test.cpp
  engine/io/model_json_test.cpp
  engine/io/problem_json_test.cpp
  engine/io/project_test.cpp
  engine/support/cubit_benchmarks.cpp
  engine/support/layer_count.cpp
  engine/support/test_solids.cpp
)
# Every suite on disk is built: a test file missing from the list above stops the configure
# instead of silently never running.
file(GLOB_RECURSE suites_on_disk RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     engine/*_test.cpp)
get_target_property(suites_listed iastudio_engine_tests SOURCES)
foreach(suite IN LISTS suites_on_disk)
  if(NOT suite IN_LIST suites_listed)
    message(FATAL_ERROR "tests/${suite} is not in iastudio_engine_tests")
  endif()
endforeach()
target_compile_definitions(iastudio_engine_tests PRIVATE
  IASTUDIO_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
  IASTUDIO_BENCH_PROBLEMS_DIR="${CMAKE_SOURCE_DIR}/bench/problems"
  IASTUDIO_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Suites of private engine pieces (union-find, lp_solve wrapper, refutation) include engine/src.
target_include_directories(iastudio_engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/engine
                                                         ${CMAKE_SOURCE_DIR}/engine/src)
# Tests may build odd fixtures (a lone face) with the kernel directly.
target_include_directories(iastudio_engine_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(iastudio_engine_tests PRIVATE iastudio_engine iastudio_geometry iastudio_generators GTest::gtest_main
  TKernel TKMath TKBRep TKTopAlgo TKPrim TKBO TKFillet TKG3d TKGeomBase nlohmann_json::nlohmann_json ZLIB::ZLIB)
iastudio_warnings(iastudio_engine_tests)
gtest_discover_tests(iastudio_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# --- CLI: exit codes and messages for every class of bad input ---
set(DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")
function(iastudio_cli_test name exit_code regex)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:iastudio-cli>;${ARGN}"
            -DEXPECT_EXIT=${exit_code} "-DEXPECT_OUTPUT=${regex}"
            -P ${CMAKE_SOURCE_DIR}/cmake/ExpectCommand.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

iastudio_cli_test(examples 0 "cam-shaft\tlobed cam.*plate-holes-N" examples)
iastudio_cli_test(info_summary 0 "example:cam-shaft: 1 volumes, 9 surfaces, 12 loops, 18 curves, 12 vertices"
                  info example:cam-shaft)
iastudio_cli_test(info_json 0 "\"volumes\": \\[.*\"surfaces\": \\[.*\"curves\": \\[.*\"vertices\": \\["
                  info example:cam-shaft --json)
iastudio_cli_test(info_asset 0 "1 volumes, 13 surfaces, 14 loops, 26 curves, 16 vertices"
                  info ${CMAKE_SOURCE_DIR}/assets/blind-hole-block.step)
iastudio_cli_test(missing_file 1 "error: [^\n]*missing.step: file does not exist" info ${DATA}/missing.step)
iastudio_cli_test(empty_file 1 "error: [^\n]*empty.step: file is empty" info ${DATA}/empty.step)
iastudio_cli_test(garbage_file 1 "error: [^\n]*garbage.step: not a STEP file" info ${DATA}/garbage.step)
iastudio_cli_test(truncated_step 1 "error: [^\n]*truncated.step: truncated STEP file" info ${DATA}/truncated.step)
iastudio_cli_test(no_solid 1 "error: [^\n]*face-only.brep: the file holds no solid" info ${DATA}/face-only.brep)
iastudio_cli_test(unknown_example 1 "error: unknown example 'nope'" info example:nope)
iastudio_cli_test(bad_plate_count 1 "error: example plate-holes-0: N must be" info example:plate-holes-0)
iastudio_cli_test(usage_no_command 2 "A subcommand is required")
iastudio_cli_test(usage_unknown_command 2 "error: unknown command .bogus." bogus)
iastudio_cli_test(usage_missing_model 2 "MODEL is required" info)
iastudio_cli_test(usage_bad_view 2 "sideways" render example:l-block --output x.png --view sideways)
iastudio_cli_test(render_bad_size 1 "error: --size 12: expected WIDTHxHEIGHT" render example:l-block --output x.png --size 12)
iastudio_cli_test(render_bad_highlight 1 "expected curve:N or surface:N" render example:l-block --output x.png --highlight edge:3)
iastudio_cli_test(render_color_needs_solve 1 "render: --color-by-f needs --solve" render example:l-block --output x.png --color-by-f)
iastudio_cli_test(render_unwritable_output 1 "cannot write /nonexistent-dir/x.png"
                  render example:l-block --output /nonexistent-dir/x.png)
iastudio_cli_test(render_missing_baseline 1 "no baseline at [^\n]*missing-baseline.png; the actual image is"
                  render example:l-block --size 160x120 --output ${IASTUDIO_RENDER_OUTPUT_DIR}/missing.png
                  --reference ${CMAKE_CURRENT_BINARY_DIR}/missing-baseline.png)

# constraints: schemes, rows and goals; bad settings exit 1 naming the entity
iastudio_cli_test(constraints_l_block 0 "surface 7: submap.*surface 7 \\(submap, i\\): curve 18 = curve 5 \\+ curve 11"
                  constraints example:l-block)
iastudio_cli_test(constraints_json 0 "\"surfaces\": \\[.*\"label\": \"\\+i\".*\"constraints\": \\[.*\"curves\": \\["
                  constraints example:cam-shaft --json)
iastudio_cli_test(constraints_settings_file 0 "loop minimum, outer loop 7\\): [^\n]* >= 12.*user constraint 1: curve 2 \\+ curve 3 >= curve 4 \\+ curve 5 \\+ 4.*curve 1: 8 hard \\[8, 8\\]"
                  constraints example:l-block --settings ${DATA}/l-block-settings.json)
iastudio_cli_test(constraints_scheme_override 0 "surface 1: pave \\(user: pave\\)"
                  constraints example:l-block --scheme surface:1=pave)
iastudio_cli_test(constraints_impossible_scheme 1 "error: surface 6: 2 loops, cannot map"
                  constraints example:through-hole-block --scheme surface:6=map)
iastudio_cli_test(constraints_nan_size 1 "error: default size: size must be a positive number \\(got nan\\)"
                  constraints example:through-hole-block --size nan)
iastudio_cli_test(constraints_zero_size 1 "error: default size: size must be a positive number \\(got 0\\)"
                  constraints example:through-hole-block --size 0)
iastudio_cli_test(constraints_negative_size 1 "size must be a positive number \\(got -2\\)"
                  constraints example:through-hole-block --size -2)
iastudio_cli_test(constraints_crossed_bounds 1 "error: curve 7: lower bound 5 exceeds upper bound 3"
                  constraints example:through-hole-block --settings ${DATA}/crossed-bounds.json)
iastudio_cli_test(constraints_missing_curve 1 "error: user constraint 1 'c2 \\+ c99 = 4': curve 99 does not exist"
                  constraints example:through-hole-block --constraint "c2 + c99 = 4")
iastudio_cli_test(constraints_missing_settings 1 "error: [^\n]*nope.json: cannot open the settings file"
                  constraints example:l-block --settings ${DATA}/nope.json)
iastudio_cli_test(constraints_bounds_loop_min_sizes 0 "surface 7 \\(loop minimum, outer loop 7\\): [^\n]* >= 12.*curve 1: 8 default \\[2, inf\\]"
                  constraints example:l-block --loop-min surface:7=12 --entity-size surface:7=0.5 --bounds curve:1=2:)
iastudio_cli_test(constraints_crossed_bounds_option 1 "error: curve 3: lower bound 5 exceeds upper bound 2"
                  constraints example:l-block --bounds curve:3=5:2)
iastudio_cli_test(constraints_bad_loop_min 1 "error: surface 7: loop minimum must be at least 1"
                  constraints example:l-block --loop-min surface:7=0)
iastudio_cli_test(constraints_bad_fix 1 "error: --fix curve:x=3: expected curve:N=K"
                  constraints example:l-block --fix curve:x=3)
iastudio_cli_test(constraints_huge_id 1 "error: --fix curve:99999999999999999999=3: 99999999999999999999 is out of range"
                  constraints example:l-block --fix curve:99999999999999999999=3)
iastudio_cli_test(constraints_malformed_number 1 "error: --goal curve:1=1e: '1e' is not a number"
                  constraints example:l-block --goal curve:1=1e)
iastudio_cli_test(constraints_zero_direction 1 "error: --sweep-direction 0,0,0: expected a finite, non-zero X,Y,Z"
                  constraints example:l-block --sweep-direction 0,0,0)

# sweeps: linking sets, paths, volume rows and the reduction; bad designations exit 1
iastudio_cli_test(sweep_direction 0 "volume 1 \\(through hole, linking set 2 vs 1\\): curve 14 = curve 2.*linking set 1 \\(outer shell\\).*linking set 2 \\(through hole\\).*reduction: 16 equalities, 9 independent"
                  constraints example:through-hole-block --sweep-direction 0,0,-1)
iastudio_cli_test(sweep_by_ids 0 "volume 1 source group 1: surfaces 7; 2 loops.*volume 1 target group 2: surfaces 6; 2 loops"
                  constraints example:through-hole-block --sweep volume:1:source=7:target=6)
iastudio_cli_test(sweep_blind 0 "volume 1 \\(blind hole, source group 2 above target group 3\\): curve 2 \\+ curve 12 >= curve 24 \\+ 1"
                  constraints example:blind-hole-block --sweep-direction 0,0,-1)
iastudio_cli_test(sweep_auto 0 "linking set 1 \\(outer shell\\): surfaces 1 2 3 4 5 6"
                  constraints example:l-block --auto-sweep)
iastudio_cli_test(sweep_json 0 "\"linking_sets\": \\[.*\"kind\": \"boss/step\".*\"groups\": \\[.*\"paths\": \\[.*\"weight\": 1.*\"reduction\": \\{"
                  constraints example:cam-shaft --sweep-direction 0,0,-1 --json)
iastudio_cli_test(sweep_same_surface 1 "error: volume 1: surface 7 is both a source and a target"
                  constraints example:through-hole-block --sweep volume:1:source=7:target=7)
iastudio_cli_test(sweep_sideways 1 "error: volume 1: linking surface [0-9]+ must be mapped or submapped"
                  constraints example:through-hole-block --sweep-direction 0,1,0)
iastudio_cli_test(sweep_missing_volume 1 "error: volume 2 does not exist"
                  constraints example:through-hole-block --sweep volume:2:source=7:target=6)
iastudio_cli_test(sweep_bad_option 1 "error: --sweep volume:1:src=7: expected volume:N:source=A,B:target=C"
                  constraints example:through-hole-block --sweep volume:1:src=7)
iastudio_cli_test(sweep_inconsistent 1 "error: the constraints are inconsistent[^\n]*\nvolume 1 \\(through hole[^\n]*\ncurve 2 fixed = 5\ncurve 14 fixed = 6"
                  constraints example:through-hole-block --sweep-direction 0,0,-1 --fix curve:14=6 --fix curve:2=5)

# projects: the CLI reads what the GUI saves; bad projects exit 1 and name the file
configure_file(data/stale.iaproj.in ${CMAKE_CURRENT_BINARY_DIR}/stale.iaproj @ONLY)
iastudio_cli_test(project_constraints 0 "volume 1 linking set 1 \\(outer shell\\).*curve 1: 8 hard \\[8, 8\\]"
                  constraints --project ${DATA}/l-block.iaproj)
iastudio_cli_test(project_and_model 1 "error: give MODEL or --project, not both"
                  constraints example:l-block --project ${DATA}/l-block.iaproj)
iastudio_cli_test(project_corrupt 1 "error: [^\n]*corrupt.iaproj: not a project file"
                  constraints --project ${DATA}/corrupt.iaproj)
iastudio_cli_test(project_newer 1 "error: [^\n]*newer.iaproj: written by a newer IA Studio"
                  constraints --project ${DATA}/newer.iaproj)
iastudio_cli_test(project_stale_model 1 "error: [^\n]*l-block.step: changed since the project was saved"
                  constraints --project ${CMAKE_CURRENT_BINARY_DIR}/stale.iaproj)
iastudio_cli_test(project_render 0 "wrote" render --project ${DATA}/l-block.iaproj
                  --output ${IASTUDIO_RENDER_OUTPUT_DIR}/project.png --size 160x120)

# solving: models and problem files; infeasible problems exit 1 with their conflicting rows
iastudio_cli_test(solve_cam_shaft 0 "example:cam-shaft: optimal in [^\n]*max f 1\\.0[0-9]*\n  curve 1: [0-9]+ \\(goal"
                  solve example:cam-shaft --sweep-direction 0,0,-1)
iastudio_cli_test(solve_report_unwritable 1 "error: [^\n]*/no-such-dir/report.html"
                  solve example:cam-shaft --report /no-such-dir/report.html)
iastudio_cli_test(solve_json 0 "\"status\": \"optimal\".*\"intervals\": [0-9]+.*\"satisfied\": true.*\"linking_sets\": \\[.*\"kind\": \"blind hole\".*\"paths\": \\[.*\"blind\": true"
                  solve example:blind-hole-block --sweep-direction 0,0,-1 --json)
iastudio_cli_test(solve_contradictory_fixes 1 "error: the constraints are inconsistent"
                  solve example:through-hole-block --sweep-direction 0,0,-1 --fix curve:14=6 --fix curve:2=5)
iastudio_cli_test(solve_infeasible_bounds 1 "error: infeasible; these rows and bounds have no integer solution together:\nsurface 1 \\(map, i\\): curve 1 = curve 3\ncurve 1 bounds \\[1, 2\\]\ncurve 3 bounds \\[5, 5\\]"
                  solve example:l-block --bounds curve:1=:2 --fix curve:3=5)
set(PROBLEMS "${CMAKE_SOURCE_DIR}/bench/problems/cubit")
iastudio_cli_test(solve_problem_infeasible 1 "infeasible in .*error: infeasible; these rows and bounds have no integer solution together:\nrow 1\nx2 bounds \\[0, inf\\]"
                  solve-problem ${PROBLEMS}/1583197819390.json.gz)
iastudio_cli_test(solve_problem_nan_time_limit 2 "--time-limit: expected seconds, more than 0 and at most 1e6, got 'nan'"
                  solve-problem ${PROBLEMS}/scale_fin_pave1_AA.json.gz --time-limit nan)
iastudio_cli_test(solve_problem_huge_time_limit 2 "--time-limit: expected seconds, more than 0 and at most 1e6, got '9.3e9'"
                  solve-problem ${PROBLEMS}/scale_fin_pave1_AA.json.gz --time-limit 9.3e9)
# solve-problem never opens the geometry library, so never loads OpenCASCADE (30-40 ms of
# dynamic linking); a model command opens it on first use (engine/src/geometry/geometry_module.h).
add_test(NAME cli.solve_problem_loads_no_kernel
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=env;LD_DEBUG=files;$<TARGET_FILE:iastudio-cli>;solve-problem;${PROBLEMS}/scale_fin_pave1_AA.json.gz"
          -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=optimal in " "-DREJECT_OUTPUT=libTKernel|libiastudio_geometry"
          -P ${CMAKE_SOURCE_DIR}/cmake/ExpectCommand.cmake)
add_test(NAME cli.info_opens_the_kernel_on_use
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=env;LD_DEBUG=files;$<TARGET_FILE:iastudio-cli>;info;example:l-block"
          -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=example:l-block: 1 volumes.*file=[^\n]*libiastudio_geometry.so[^\n]*dynamically loaded"
          -P ${CMAKE_SOURCE_DIR}/cmake/ExpectCommand.cmake)
set_tests_properties(cli.solve_problem_loads_no_kernel cli.info_opens_the_kernel_on_use
                     PROPERTIES LABELS cli TIMEOUT 120)
iastudio_cli_test(import_crashing_step 1 "error: [^\n]*vector-direction-is-a-point.step: the STEP file holds no shape the reader could transfer"
                  info ${DATA}/fuzz/vector-direction-is-a-point.step)
iastudio_cli_test(import_crashing_step_missing_reference 1 "error: [^\n]*vector-direction-missing.step: the STEP file holds no shape the reader could transfer"
                  info ${DATA}/fuzz/vector-direction-missing.step)
# Found by the robustness campaign (bench/bench_robustness.cpp): a refused number said nothing.
iastudio_cli_test(solve_problem_bound_beyond_range 1 "error: x1: bound 1099511627777 outside \\+-2\\^40"
  solve-problem ${DATA}/fuzz/problem-bound-beyond-range.json)
# Found by the fuzz stage: a goal of 1.6e17 made the level search lower its level one interval at
# a time past its time limit (11 s at --time-limit 1; the test allows 1.5 s for the sanitizer build).
iastudio_cli_test(solve_problem_huge_goal_keeps_time_limit 0 "feasible-not-proved-optimal in (0\\.[0-9]+|1\\.[0-4][0-9]*) s"
  solve-problem ${DATA}/fuzz/problem-huge-goal.json --time-limit 1)
iastudio_cli_test(solve_denormal_size 1 "error: curve 1: a goal of inf intervals \\(length 4 / size [^)]*\\) is beyond the largest supported, 2\\^40"
  solve example:l-block --settings ${DATA}/fuzz/settings-denormal-size.json)
iastudio_cli_test(solve_tiny_size_option 1 "error: curve 1: a goal of 4e\\+300 intervals"
  solve example:l-block --size 1e-300)
# An option value of 20,000 nested brackets overflowed the stack inside CLI11 (the campaign).
string(REPEAT "[" 20000 deep_brackets)
iastudio_cli_test(option_deep_brackets 2 "error: argument 4 has brackets nested 20000 deep \\(at most 16\\)"
  solve example:l-block --fix "${deep_brackets}curve:1=3")
iastudio_cli_test(solve_problem_empty 1 "error: [^\n]*empty-problem.json: no variables: nothing to solve"
                  solve-problem ${DATA}/empty-problem.json)
iastudio_cli_test(solve_problem_device 1 "error: /dev/zero: not a regular file \\(the problem file must be a file\\)"
                  solve-problem /dev/zero)
iastudio_cli_test(solve_problem_pave1 0 "scale_fin_pave1_AA: optimal in [^\n]*max f 1, sum f 1266, violations 0 rows 0 bounds"
                  solve-problem ${PROBLEMS}/scale_fin_pave1_AA.json.gz)

# exports: Cubit journal, Gmsh .geo, JSON; an unwritable output is refused and nothing is written
iastudio_cli_test(export_gmsh 0 "wrote [^\n]*cam.geo \\(gmsh\\)" export example:cam-shaft --sweep-direction 0,0,-1
                  --format gmsh --output ${CMAKE_CURRENT_BINARY_DIR}/cam.geo)
iastudio_cli_test(export_cubit 0 "wrote [^\n]*cam.jou \\(cubit\\)" export example:cam-shaft --sweep-direction 0,0,-1
                  --format cubit --output ${CMAKE_CURRENT_BINARY_DIR}/cam.jou)
# closed curves: at least 3 intervals by default; the minimum is the user's to change
iastudio_cli_test(closed_curve_min_zero 1 "error: closed curve minimum must be at least 1 \\(got 0\\)"
                  solve example:through-hole-block --closed-curve-min 0)
iastudio_cli_test(closed_curve_min_word 1 "error: --closed-curve-min three: expected a whole number"
                  solve example:through-hole-block --closed-curve-min three)
# --auto-sweep sweeps every volume it can and names the others with the reason
iastudio_cli_test(auto_sweep_per_volume 0 "optimal in [^\n]*\n  unswept: volume 2: no sweep direction fits \\(no planar surface to sweep from\\)"
                  solve ${DATA}/box-and-sphere.step --auto-sweep)
# A STEP read past --import-timeout is stopped (in its child process) and named
iastudio_cli_test(import_timeout 1 "error: [^\n]*plate-holes-4.step: the STEP reader did not finish in 0.001 s"
                  info ${CMAKE_SOURCE_DIR}/assets/plate-holes-4.step --import-timeout 0.001)
# Imprint and merge: the readiness report names the touching pair; merge shares it
iastudio_cli_test(info_not_merged 0 "not merged: surface 2 of volume 1 overlaps surface 7 of volume 2 but is not merged\n  1 touching surface pair is not merged"
                  info ${DATA}/two-touching-boxes.step)
iastudio_cli_test(info_merge 0 "surface 2 \\(plane, merged between volumes 1 and 2\\)[^\n]*\n.*merged: 1 surfaces and 4 curves shared between volumes\n$"
                  info ${DATA}/two-touching-boxes.step --merge)
iastudio_cli_test(merge_brep 0 "2 volumes, 1 touching surface pair merged in [0-9.e-]+ s: 11 surfaces \\(1 shared\\), 20 curves \\(4 shared\\)\nwrote [^\n]*merged.brep"
                  merge ${DATA}/two-touching-boxes.step --output ${CMAKE_CURRENT_BINARY_DIR}/merged.brep)
iastudio_cli_test(merge_overlapping 1 "error: volume 1 overlaps another volume: the merge would split it into 2 volumes"
                  merge ${DATA}/two-overlapping-boxes.step --output ${CMAKE_CURRENT_BINARY_DIR}/never.step)
iastudio_cli_test(merge_bad_extension 1 "error: [^\n]*merged.txt: expected a .step, .stp or .brep file to write"
                  merge ${DATA}/two-touching-boxes.step --output ${CMAKE_CURRENT_BINARY_DIR}/merged.txt)
# A sweep per volume wins over the global one: the stud swept up, the rest down.
iastudio_cli_test(sweep_per_volume 0 "volume 3 path 1 \\(linking set 1, group 1 loop 1 -> group 2\\): \\+c37 \\+c35 \\+c25 \\+c14 \\+c32"
                  constraints example:bolted-plates --sweep-direction 0,0,-1 --sweep volume:3:direction=0,0,1)
iastudio_cli_test(sweep_per_volume_zero 1 "error: --sweep volume:2:direction=0,0,0: expected a finite, non-zero X,Y,Z"
                  solve example:bolted-plates --sweep volume:2:direction=0,0,0)
iastudio_cli_test(solve_merged_assembly 0 "example:bolted-plates: optimal in"
                  solve example:bolted-plates --auto-sweep)
# check-mesh: Gmsh meshes the export; every curve carries our intervals, every face is quads
iastudio_cli_test(check_mesh 0 "example:cam-shaft: 18 of 18 curves agree; 9 of 9 faces all quads \\(4 structured checked\\); [0-9,]+ quads, 0 triangles"
                  check-mesh example:cam-shaft --auto-sweep)
iastudio_cli_test(check_mesh_no_gmsh 1 "gmsh not found \\('/nonexistent/gmsh'\\): install gmsh"
                  check-mesh example:through-hole-block --gmsh /nonexistent/gmsh)
iastudio_cli_test(export_unwritable 1 "error: /nonexistent-dir/cam.geo.brep: cannot write"
                  export example:cam-shaft --format gmsh --output /nonexistent-dir/cam.geo)

# --- claims checked by another solver: CBC (bench/verify-optimality.sh, docs/solver.md) ---
# The CLI's optimal and infeasible answers on generated, perturbed, real-file and assembly
# problems, each proved by CBC on its first levels; and the checker's own power: a worse answer
# and a false infeasible claim are caught.
find_program(IASTUDIO_CBC cbc)
find_program(IASTUDIO_PYTHON python3)
if(IASTUDIO_CBC AND IASTUDIO_PYTHON)
  set(VERIFY_DATA "${DATA}/verify")
  file(GLOB verify_problems "${VERIFY_DATA}/*.json.gz")
  list(LENGTH verify_problems verify_count)
  add_test(NAME verify.claims_proved_by_cbc
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=bash;${CMAKE_SOURCE_DIR}/bench/verify-optimality.sh;--cli;$<TARGET_FILE:iastudio-cli>;--levels;3;${verify_problems}"
            -DEXPECT_EXIT=0
            "-DEXPECT_OUTPUT=files ${verify_count}: every checked level proved ${verify_count}, a level undecided 0, a claimed optimum beaten or a failure 0"
            -P ${CMAKE_SOURCE_DIR}/cmake/ExpectCommand.cmake)
  set(verifier "${IASTUDIO_PYTHON};${CMAKE_SOURCE_DIR}/bench/verify-optimality.py;${VERIFY_DATA}/two-curves.json")
  add_test(NAME verify.worse_answer_caught
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${verifier};${VERIFY_DATA}/two-curves-worse-answer.json"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=COUNTEREXAMPLE better from rank 1: 1.16666667 vs 1.33333333"
            -P ${CMAKE_SOURCE_DIR}/cmake/ExpectCommand.cmake)
  add_test(NAME verify.false_infeasible_claim_caught
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${verifier};${VERIFY_DATA}/two-curves-infeasible-claim.json"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=infeasible claimed: COUNTEREXAMPLE"
            -P ${CMAKE_SOURCE_DIR}/cmake/ExpectCommand.cmake)
  add_test(NAME verify.optimum_proved
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${verifier};${VERIFY_DATA}/two-curves-optimum.json"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=level 1: ratio 1.16666667, 1 ratios at or above: proved"
            -P ${CMAKE_SOURCE_DIR}/cmake/ExpectCommand.cmake)
  set_tests_properties(verify.claims_proved_by_cbc verify.worse_answer_caught
                       verify.false_infeasible_claim_caught verify.optimum_proved
                       PROPERTIES LABELS verify TIMEOUT 300)
else()
  message(STATUS "CBC or python3 not found: the verify tests are left out (cmake/setup.sh "
                 "installs coinor-cbc)")
endif()

# --- headless render regression tests (OSMesa unless said otherwise) ---
foreach(example through-hole-block blind-hole-block cam-shaft plate-holes-16 fig10-target-hole
                fig11-a fig11-b fig11-c l-block bolted-plates stacked-blocks-4)
  iastudio_render_test(${example} example:${example})
endforeach()
iastudio_render_test(cam-shaft-top example:cam-shaft VIEW top)
iastudio_render_test(cam-shaft-front example:cam-shaft VIEW front)
iastudio_render_test(cam-shaft-asset ${CMAKE_SOURCE_DIR}/assets/cam-shaft.step BASELINE cam-shaft)
iastudio_render_test(cam-shaft-highlight example:cam-shaft ARGS --highlight surface:7)
# A selected surface with its vertex types (C/S/E/R glyphs) and i-j labelled arrows.
iastudio_render_test(l-block-cap-overlay example:l-block SIZE 480x360 ARGS --highlight surface:8)
iastudio_render_test(cam-shaft-flank-overlay example:cam-shaft SIZE 480x360 ARGS --highlight surface:3)
# Sweeps: linking sets coloured, sources/targets labelled, super-/sub-vertices, path tubes.
iastudio_render_test(cam-shaft-sweep example:cam-shaft SIZE 480x360 ARGS --sweep-direction 0,0,-1)
iastudio_render_test(plate-holes-9-sweep example:plate-holes-9 SIZE 480x360 ARGS --sweep-direction 0,0,-1)
# Solved: each curve's intervals as node marks and counts.
iastudio_render_test(cam-shaft-solved example:cam-shaft SIZE 480x360 ARGS --sweep-direction 0,0,-1 --solve)
iastudio_render_test(cam-shaft-colored-by-f example:cam-shaft SIZE 480x360 ARGS --sweep-direction 0,0,-1 --solve --color-by-f --goal curve:3=12)
# A selected constraint row's curves drawn thick (the blind hole's order row).
iastudio_render_test(blind-hole-block-row example:blind-hole-block SIZE 480x360
                     ARGS --sweep-direction 0,0,-1 --row sweep-order)
# An assembly with its outer volumes hidden: the stud's linking set through both plates and the
# nut, the lower plate's sweep, curves merged between volumes in their own colour.
iastudio_render_test(bolted-plates-inside example:bolted-plates SIZE 480x360
                     ARGS --hide-volume 1 --hide-volume 4 --sweep-direction 0,0,-1 --solve)
# Transparent surfaces show the target hole's far faces and its path; wireframe draws curves only.
iastudio_render_test(fig10-target-hole-transparent example:fig10-target-hole SIZE 480x360
                     ARGS --sweep-direction 0,0,-1 --surfaces transparent)
iastudio_render_test(cam-shaft-wireframe example:cam-shaft SIZE 480x360
                     ARGS --sweep-direction 0,0,-1 --solve --surfaces wireframe)
iastudio_cli_test(render_bad_surfaces 2 "--surfaces: .*shaded.*transparent.*wireframe"
                  render example:l-block --output x.png --surfaces glass)
# EGL gives the same pixels as OSMesa: the same baseline serves.
iastudio_render_test(cam-shaft-egl example:cam-shaft BACKEND egl BASELINE cam-shaft)
# The comparison can fail: a highlighted curve, a different solid, another view.
iastudio_render_test(mismatch-highlighted-curve example:cam-shaft BASELINE cam-shaft
                     EXPECT_MISMATCH ARGS --highlight curve:9)
iastudio_render_test(mismatch-other-solid example:through-hole-block BASELINE blind-hole-block
                     EXPECT_MISMATCH)
iastudio_render_test(mismatch-other-view example:l-block VIEW right BASELINE l-block EXPECT_MISMATCH)
iastudio_render_test(mismatch-hidden-volume example:bolted-plates BASELINE bolted-plates
                     EXPECT_MISMATCH ARGS --hide-volume 1)

# --- GUI under Xvfb (one ctest entry: the suite needs an X server to start) ---
if(IASTUDIO_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_executable(iastudio_ui_tests ui/gui_fixture.cpp ui/gui_view_test.cpp ui/gui_editing_test.cpp
                                   ui/gui_project_test.cpp ui/gui_quality_test.cpp
                                   ui/gui_help_test.cpp ui/gui_responsiveness_test.cpp
                                   ui/sweep_overlay_test.cpp ui/label_layer_test.cpp
                                   ui/gui_table_test.cpp ui/static_layer_pass_test.cpp
                                   ui/shader_warm_up_test.cpp)
  target_compile_definitions(iastudio_ui_tests PRIVATE
    IASTUDIO_BASELINE_DIR="${IASTUDIO_BASELINE_DIR}"
    IASTUDIO_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    IASTUDIO_TEST_OUTPUT_DIR="${IASTUDIO_RENDER_OUTPUT_DIR}")
  target_link_libraries(iastudio_ui_tests PRIVATE iastudio_ui Qt6::Test GTest::gtest)
  add_executable(iastudio_crash_helper ui/crash_helper.cpp)
  target_link_libraries(iastudio_crash_helper PRIVATE iastudio_ui)
  iastudio_warnings(iastudio_crash_helper)
  add_dependencies(iastudio_ui_tests iastudio_crash_helper)
  target_compile_definitions(iastudio_ui_tests PRIVATE
    IASTUDIO_CRASH_HELPER="$<TARGET_FILE:iastudio_crash_helper>")
  iastudio_warnings(iastudio_ui_tests)
  add_test(NAME ui.gui COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24"
                               $<TARGET_FILE:iastudio_ui_tests>)
  set_tests_properties(ui.gui PROPERTIES LABELS gui TIMEOUT 300)
endif()
