# The time-step loop. spring_gather_v3.cpp is the AVX2 copy of the spring loop's gather, picked
# at run time where the CPU has it; no FMA contraction (bit-identical to the scalar loop), and
# sqrt without errno so that it stays a vector instruction.
target_sources(cdem PRIVATE solver.cpp run.cpp options.cpp fiber_coupling.cpp spring_gather.cpp erosion_bound.cpp
                            ownership.cpp balance.cpp rate_strength.cpp)
# solver.cpp: sqrt without errno (errno is never read), so that the spring kernel's closed-crack
# branch (springs_intact) stays a vector loop: with errno, GCC guards each sqrt with a branch.
# -Wno-psabi: the element pass's 4-double helpers return vectors; they are inlined into its clones.
# -ffp-contract=off: the element pass's and the spring kernel's AVX-512 clones have FMA (part of AVX512F) and must not fuse
# a * b + c (the avx2 and default clones have none: the option changes nothing in them).
set_source_files_properties(solver.cpp TARGET_DIRECTORY cdem PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi;-ffp-contract=off")
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v3 CDEM_HAVE_MARCH_X86_64_V3)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CDEM_HAVE_MARCH_X86_64_V3)
  target_sources(cdem PRIVATE spring_gather_v3.cpp)
  set_source_files_properties(spring_gather.cpp TARGET_DIRECTORY cdem PROPERTIES
                              COMPILE_DEFINITIONS CDEM_SPRING_GATHER_X86=1)
  set_source_files_properties(spring_gather_v3.cpp TARGET_DIRECTORY cdem PROPERTIES
                              COMPILE_OPTIONS "-march=x86-64-v3;-ffp-contract=off;-fno-math-errno")
endif()
