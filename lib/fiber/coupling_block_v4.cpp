// The AVX-512 copy of the block kernels (-march=x86-64-v4, no FMA contraction: CMakeLists.txt).
#define CDEM_FIBER_BLOCK_NS v4
#include "fiber/coupling_block_impl.hpp"
