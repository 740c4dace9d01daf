# Benchmarks: separate programs, run by hand; their results live beside them as Markdown.
add_executable(iastudio-bench-sweep bench_sweep.cpp)
target_link_libraries(iastudio-bench-sweep PRIVATE iastudio_engine)
iastudio_warnings(iastudio-bench-sweep)

add_executable(iastudio-bench-cubit bench_cubit.cpp)
target_link_libraries(iastudio-bench-cubit PRIVATE iastudio_engine)
iastudio_warnings(iastudio-bench-cubit)
