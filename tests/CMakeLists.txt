# GoogleTest suites, one folder per concern; every test is registered with CTest.
include(GoogleTest)
# Tools are exercised by tests through their paths in the build tree.
set(CDEM_BIN_DIR ${CMAKE_BINARY_DIR}/bin)

# cdem_test(name src...) : a GoogleTest executable linked to libcdem, discovered by CTest.
function(cdem_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cdem GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CDEM_BIN_DIR="${CDEM_BIN_DIR}"
                             CDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One OpenMP thread per test process: ctest -j2 runs two at once on two cores.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

foreach(dir core io mesh model material interface contact fiber solver fiber_solver crack report tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
