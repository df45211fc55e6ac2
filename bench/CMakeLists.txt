# Benchmarks (not tests): see docs/performance.md for how to run them.
add_executable(grist_settle_bench settle_bench.cpp)
target_link_libraries(grist_settle_bench PRIVATE grist_lib grist_warnings)
target_compile_options(grist_settle_bench PRIVATE ${GRIST_OPT_FLAGS})

# The contact law alone (Google Benchmark): throughput and latency per contact.
find_package(benchmark REQUIRED)
add_executable(grist_contact_law_bench contact_law_bench.cpp)
target_link_libraries(grist_contact_law_bench PRIVATE grist_lib grist_warnings benchmark::benchmark)
target_compile_options(grist_contact_law_bench PRIVATE ${GRIST_OPT_FLAGS})
