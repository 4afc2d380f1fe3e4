# cdem-bench: the grind-time benchmark of the CDEM step (bench/run.sh runs it, issue 7).
add_executable(cdem-bench cdem-bench.cpp)
target_link_libraries(cdem-bench PRIVATE cdem)
target_compile_options(cdem-bench PRIVATE -Wall -Wextra)
set_target_properties(cdem-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# cdem-machine: the host's cache-line round trip between cores and memory bandwidth (bench/run.sh
# writes them into results/bench.md's machine line).
find_package(Threads REQUIRED)
add_executable(cdem-machine cdem-machine.cpp)
target_link_libraries(cdem-machine PRIVATE cdem Threads::Threads)
target_compile_options(cdem-machine PRIVATE -Wall -Wextra)
set_target_properties(cdem-machine PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# cdem-reuse: how much reuse across steps a model's mesh allows within a cache (counts, no timing;
# the evidence for the large meshes' gap in bench/changes.md, session 19).
add_executable(cdem-reuse cdem-reuse.cpp)
target_link_libraries(cdem-reuse PRIVATE cdem)
target_compile_options(cdem-reuse PRIVATE -Wall -Wextra)
set_target_properties(cdem-reuse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# cdem-boxes: the block contact's grid broad phase against CGAL's box_intersection_d on a run's
# state (the measurement behind the grid, docs/model.md).
add_executable(cdem-boxes cdem-boxes.cpp)
target_link_libraries(cdem-boxes PRIVATE cdem)
target_compile_options(cdem-boxes PRIVATE -Wall -Wextra)
set_target_properties(cdem-boxes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
