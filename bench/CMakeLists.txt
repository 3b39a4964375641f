# Benchmarks print figures; they are not tests.
add_executable(bench_hopf bench_hopf.c)
target_link_libraries(bench_hopf PRIVATE hunting m)
