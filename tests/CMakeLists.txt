# Tests: every tests/cpp/**/test_*.cpp goes into one GoogleTest executable, capnmm_tests (each
# TEST is its own ctest test); each tests/python/test_*.py is one ctest test that runs pytest on
# it against the freshly built package and CLI. New files are picked up by the globs on the next build.
find_package(GTest REQUIRED)

file(GLOB_RECURSE CAPNMM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_*.cpp)
add_executable(capnmm_tests ${CAPNMM_TEST_SOURCES})
target_link_libraries(capnmm_tests PRIVATE capnmm_io capnmm_cover capnmm_integrator capnmm_contact capnmm_dynamics capnmm_scene capnmm_skeleton GTest::gtest GTest::gtest_main)
target_include_directories(capnmm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
set_target_properties(capnmm_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CAPNMM_BIN_DIR})

include(GoogleTest)
# PRE_TEST: list the tests when ctest runs, so a crashing test binary cannot break the build.
# One OpenMP thread per test (OMP_NUM_THREADS=1; a test that needs more sets them): ctest -j runs
# tests side by side, and OpenMP threads waiting at a loop's end on a core another test holds
# spin, which made a 4-minute test take over 15.
gtest_discover_tests(capnmm_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_MODE PRE_TEST
                     DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

# One ctest test per tests/python/test_*.py file (python.<file>), so that ctest reports each,
# runs them side by side (-j) and gives each its own generous limit (the longest, the quick
# specimens study, takes about 11 minutes on an idle core).
file(GLOB CAPNMM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(test_file ${CAPNMM_PYTHON_TESTS})
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
           COMMAND ${Python_EXECUTABLE} -m pytest ${test_file} -q -p no:cacheprovider
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(
    python.${test_name}
    PROPERTIES ENVIRONMENT
               "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CAPNMM_CLI=$<TARGET_FILE:capnmm_cli>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1"
               TIMEOUT 3600)
endforeach()

# Benchmarks (not tests): tests/bench/, results in doc/benchmarks.md.
add_executable(capnmm_bench_capillary ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_capillary.cpp)
target_link_libraries(capnmm_bench_capillary PRIVATE capnmm_capillary)
target_include_directories(capnmm_bench_capillary PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
set_target_properties(capnmm_bench_capillary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CAPNMM_BIN_DIR})

add_executable(capnmm_bench_nmm ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_nmm.cpp)
target_link_libraries(capnmm_bench_nmm PRIVATE capnmm_scene)
set_target_properties(capnmm_bench_nmm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CAPNMM_BIN_DIR})

add_executable(capnmm_bench_coupled ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_coupled.cpp)
target_link_libraries(capnmm_bench_coupled PRIVATE capnmm_scene)
set_target_properties(capnmm_bench_coupled PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CAPNMM_BIN_DIR})
