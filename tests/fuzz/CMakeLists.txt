# The libFuzzer target on the workflow loader (clang only): configure a separate
# build with -DBEDLOAD_FUZZ=ON; tests/fuzz/run_fuzz.sh does it all.
add_executable(fuzz_workflow_loader fuzz_workflow_loader.cpp)
target_link_libraries(fuzz_workflow_loader PRIVATE bedload_framework)
target_compile_options(fuzz_workflow_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_workflow_loader PRIVATE -fsanitize=fuzzer)
set_target_properties(fuzz_workflow_loader PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
