#pragma once
// The gather of the spring loop (Solver::spring_forces, Eq. 15): for a block of virtual surfaces,
// the current unit normal of each surface's a-side face and each node pair's relative
// displacement increment du = (v_b - v_a) dt, written into the block's planes for the semi-spring
// kernel, with each pair's broken flag as a double.
//
// Two copies with the same arithmetic, bit for bit: the scalar loop, and an AVX2 one that takes
// four surfaces at a time (spring_gather_v3.cpp): each node's x, y, z are one 4-double load, and
// four loads are transposed into lanes of surfaces (or of pairs), so the normal's cross product,
// square root and division run once for four faces. Same operations in the same order per lane,
// no FMA contraction: the results are those of the scalar loop.
#include <cstdint>

namespace cdem {

/// The inputs of one block: surfaces s0 .. s1 - 1 of nvs. vsg: 8 offsets per surface (3 x node:
/// a0 b0 a1 b1 a2 b2, then the a-side nodes that span the normal with a0, Solver::vs_gather_);
/// x0, u, v: 3 per node; sbr: the pairs' broken flags (3 per surface); dt: the step.
struct SpringGatherIn {
  std::int64_t s0 = 0, s1 = 0, nvs = 0;
  const std::uint32_t* vsg = nullptr;
  const double* x0 = nullptr;
  const double* u = nullptr;
  const double* v = nullptr;
  const std::uint8_t* sbr = nullptr;
  double dt = 0;
};

/// The block's planes, kB doubles apart (pair q = 3 (s - s0) + k of the block): nrm (x, y, z: the
/// unit normal of the pair's surface), dub (x, y, z: its increment), brk (its broken flag; nullptr:
/// not written, for a block with no broken pair, whose kernel does not read the flags).
struct SpringGatherOut {
  int stride = 0;  // kB
  double* nrm = nullptr;
  double* dub = nullptr;
  double* brk = nullptr;
};

/// Faces between a prefetch of a surface's b-side velocities and their use: the b side is a
/// neighbour block, near but not next in memory.
constexpr int kGatherAhead = 16;

/// The gather of one block. vec: the AVX2 copy may be used (where the CPU has it) for the block's
/// whole groups of four surfaces, the rest by the scalar loop; the caller allows it only where
/// every node's 4-double load stays inside x0, u and v (offset + 3 < 3 x nodes).
void spring_gather(const SpringGatherIn& in, const SpringGatherOut& out, bool vec);

/// The semi-springs' forces into the block nodes i0 .. i1 - 1 (the second half of the spring
/// loop): f_i += the sum of its pairs' forces, in the pairs' order from 0, +F where node i is a
/// pair's side b and -F where it is side a. pair_x: 3 per node, the index 3 p of its k-th pair's
/// force (an unused entry: the zero pair after the last); side_a: per node, bit k set where the
/// node is side a of its k-th pair; pair_force: x, y, z per pair (the AVX2 copy loads 4 doubles
/// at 3 p: the array holds one double after the last pair).
/// vec: the AVX2 copy may be used (same operations per component, the same bits).
void spring_node_gather(std::int64_t i0, std::int64_t i1, const std::int32_t* pair_x, const std::uint8_t* side_a,
                        const double* pair_force, double* f, bool vec);

/// True when spring_gather's AVX2 copy is built and this CPU runs it.
bool spring_gather_vectorised();

namespace v3 {
/// The AVX2 copy for surfaces s0 .. s1 - 1 (s1 - s0 a multiple of 4); the pairs' places in the
/// planes count from in.s0.
void spring_gather4(const SpringGatherIn& in, const SpringGatherOut& out, std::int64_t s0, std::int64_t s1);
/// The AVX2 copy of spring_node_gather.
void spring_node_gather(std::int64_t i0, std::int64_t i1, const std::int32_t* pair_x, const std::uint8_t* side_a,
                        const double* pair_force, double* f);
}  // namespace v3

}  // namespace cdem
