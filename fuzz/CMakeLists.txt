# libFuzzer target over the YAML scenario front end (docs/fuzzing.md).
# Configured only with -DGRIST_FUZZ=ON and clang; the top-level CMakeLists
# then compiles everything with -fsanitize=fuzzer-no-link,address,undefined.
add_executable(grist_fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(grist_fuzz_scenario PRIVATE grist_lib grist_warnings)
target_compile_options(grist_fuzz_scenario PRIVATE -fsanitize=fuzzer)
target_link_options(grist_fuzz_scenario PRIVATE -fsanitize=fuzzer)

# The checkpoint reader past the checksum (fuzz/fuzz_checkpoint.cpp).
add_executable(grist_fuzz_checkpoint fuzz_checkpoint.cpp)
target_link_libraries(grist_fuzz_checkpoint PRIVATE grist_lib grist_warnings)
target_compile_options(grist_fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
target_link_options(grist_fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
