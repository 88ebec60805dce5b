# Benchmark helpers (the benchmarks themselves are scripts: tests/benchmarks/run).
add_executable(pairCount pairCount.cpp)
target_link_libraries(pairCount PRIVATE sphPhysics)
# Test programs stay out of bin/, which RunFunctions puts on PATH.
set_target_properties(pairCount PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)

# A smoke run of the benchmark command: every table and plot is written.
add_test(NAME Benchmarks.smokeRunWritesTablesCsvAndPlots
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkBenchmarkSmoke ${CMAKE_CURRENT_BINARY_DIR}/smokeResults)
set_tests_properties(Benchmarks.smokeRunWritesTablesCsvAndPlots PROPERTIES TIMEOUT 300
    ENVIRONMENT "SPH_BIN_DIR=$<TARGET_FILE_DIR:sphFoam>;SPH_TEST_BIN_DIR=$<TARGET_FILE_DIR:pairCount>;${SPH_TEST_ENVIRONMENT}")
