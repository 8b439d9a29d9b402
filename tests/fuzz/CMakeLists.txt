# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++ -DFLEXARM_BUILD_FUZZERS=ON
# and -DFLEXARM_SANITIZE=address,undefined,fuzzer-no-link so that flexarm::io is instrumented too.
add_executable(fuzz_spec fuzz_spec.cpp)
target_link_libraries(fuzz_spec PRIVATE flexarm::io)
target_compile_options(fuzz_spec PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_spec PRIVATE -fsanitize=fuzzer,address,undefined)
