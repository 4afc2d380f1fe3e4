// The AVX2 copy of the block kernels (-march=x86-64-v3, no FMA contraction: CMakeLists.txt).
#define CDEM_FIBER_BLOCK_NS v3
#include "fiber/coupling_block_impl.hpp"
