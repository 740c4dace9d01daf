# libFuzzer harnesses over the engine's parsers and the solver (cmake/fuzz.sh builds and runs them
# with AddressSanitizer and UndefinedBehaviorSanitizer; the engine is compiled with coverage).
foreach(name problem project settings solver step user_constraint)
  add_executable(iastudio_fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(iastudio_fuzz_${name} PRIVATE iastudio_engine)
  target_link_options(iastudio_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  iastudio_warnings(iastudio_fuzz_${name})
endforeach()
# The harnesses that read or build models load the geometry library at start, not by the
# engine's dlopen on the first input, so that libFuzzer sees its coverage from the first run.
foreach(name settings step user_constraint)
  target_link_libraries(iastudio_fuzz_${name} PRIVATE iastudio_geometry)
endforeach()
