# Runs the seakeep executable on every broken input of tests/data/bad (MANIFEST: mesh files, run
# through check-mesh; CLI_CASES: file, subcommand, expected message) and on the shipped examples.
add_executable(cli_tests test_cli.cpp test_sweeps.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest GTest::gtest_main seakeep_warnings)
add_dependencies(cli_tests seakeep)
target_compile_definitions(cli_tests PRIVATE SEAKEEP_EXE="$<TARGET_FILE:seakeep>"
                           SEAKEEP_TEST_DATA_DIR="${SEAKEEP_TEST_DATA_DIR}" SEAKEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SEAKEEP_CLI_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch"
                           SEAKEEP_MPIEXEC="${SEAKEEP_MPIEXEC}"
                           SEAKEEP_MPI_LSAN_SUPPRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/lsan_mpi.supp")
# The sanitizers' exit codes (86 ASan, 87 UBSan) are set by the asan-ubsan test preset.
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
