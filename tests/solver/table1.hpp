#pragma once
// The paper's Table 1 materials for the solver tests: the plain concrete (rho, E, nu, C, T,
// phi, psi; C from Eq. 20) and the 30CrMnSiA projectile (linear elastic).
#include "model/model.hpp"

namespace cdem::test {
inline const MaterialParams kConcrete{2500, 33.1e9, 0.2, 12.1e6, 1.0e6, 40, 10};
inline const MaterialParams kSteel{7850, 196e9, 0.3, 0, 0, 0, 0};
}  // namespace cdem::test
