# iastudio_render_test(NAME MODEL [VIEW v] [SIZE WxH] [THRESHOLD t] [BASELINE name]
#                      [BACKEND b] [EXPECT_MISMATCH] [ARGS ...])
# Renders MODEL with the real CLI and compares it with tests/baselines/<BASELINE or NAME>.png.
# A missing baseline fails and says where the actual image was written.
# EXPECT_MISMATCH: the test passes only when the comparison reports a difference (proves the
# comparison can fail).
set(IASTUDIO_BASELINE_DIR "${CMAKE_SOURCE_DIR}/tests/baselines")
set(IASTUDIO_RENDER_OUTPUT_DIR "${CMAKE_BINARY_DIR}/render-output")
file(MAKE_DIRECTORY "${IASTUDIO_RENDER_OUTPUT_DIR}")

function(iastudio_render_test name model)
  cmake_parse_arguments(RT "EXPECT_MISMATCH" "VIEW;SIZE;THRESHOLD;BASELINE;BACKEND" "ARGS" ${ARGN})
  if(NOT RT_VIEW)
    set(RT_VIEW iso)
  endif()
  if(NOT RT_SIZE)
    set(RT_SIZE 320x240)
  endif()
  if(NOT RT_THRESHOLD)
    set(RT_THRESHOLD 0.15)
  endif()
  if(NOT RT_BASELINE)
    set(RT_BASELINE ${name})
  endif()
  if(NOT RT_BACKEND)
    set(RT_BACKEND osmesa)
  endif()
  add_test(NAME render.${name}
    COMMAND iastudio-cli render ${model}
      --output "${IASTUDIO_RENDER_OUTPUT_DIR}/${name}.png"
      --reference "${IASTUDIO_BASELINE_DIR}/${RT_BASELINE}.png"
      --size ${RT_SIZE} --view ${RT_VIEW} --threshold ${RT_THRESHOLD} --backend ${RT_BACKEND}
      ${RT_ARGS})
  set_tests_properties(render.${name} PROPERTIES LABELS render TIMEOUT 120)
  if(RT_EXPECT_MISMATCH)
    set_tests_properties(render.${name} PROPERTIES PASS_REGULAR_EXPRESSION "image differs from")
  endif()
endfunction()
