# Random short fibres (Sec. 3.3) and their coupling to the blocks (Sec. 3.4, Eq. 22-27).
# coupling.hpp and rod.hpp are header-only kernels for the solver's inner loop; coupling_block*
# their vectorised block form, one copy per x86-64 level (baseline, v3 = AVX2, v4 = AVX-512)
# picked at run time. No FMA contraction in any copy (bit-identical to the scalar kernels); the
# other two options only let the selects and sqrt vectorise (coupling_block_impl.hpp).
target_sources(cdem PRIVATE tet_locator.cpp domain.cpp orientation.cpp generate.cpp
               fiber_file.cpp insertion.cpp material.cpp coupling_block.cpp)
set(_cdem_block_opts -ffp-contract=off -fno-trapping-math -fno-math-errno)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v4 CDEM_HAVE_MARCH_X86_64_V4)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CDEM_HAVE_MARCH_X86_64_V4)
  target_sources(cdem PRIVATE coupling_block_v3.cpp coupling_block_v4.cpp)
  set_source_files_properties(coupling_block.cpp TARGET_DIRECTORY cdem PROPERTIES
                              COMPILE_OPTIONS "${_cdem_block_opts}" COMPILE_DEFINITIONS CDEM_FIBER_BLOCK_X86=1)
  set_source_files_properties(coupling_block_v3.cpp TARGET_DIRECTORY cdem PROPERTIES
                              COMPILE_OPTIONS "${_cdem_block_opts};-march=x86-64-v3")
  set_source_files_properties(coupling_block_v4.cpp TARGET_DIRECTORY cdem PROPERTIES
                              COMPILE_OPTIONS "${_cdem_block_opts};-march=x86-64-v4")
else()
  set_source_files_properties(coupling_block.cpp TARGET_DIRECTORY cdem PROPERTIES
                              COMPILE_OPTIONS "${_cdem_block_opts}")
endif()
