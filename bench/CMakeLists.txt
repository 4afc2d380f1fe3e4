# cdem-bench: the grind-time benchmark of the CDEM step (bench/run.sh runs it, issue 7).
add_executable(cdem-bench cdem-bench.cpp)
target_link_libraries(cdem-bench PRIVATE cdem)
target_compile_options(cdem-bench PRIVATE -Wall -Wextra)
set_target_properties(cdem-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
