// Joint-space inertia matrix by the composite-rigid-body algorithm (RBDA §6.2, Table 6.2).
#pragma once

#include "stuntman/featherstone/kinematics.hpp"

namespace stuntman::fs {

// H(q) (nv×nv, symmetric positive definite), written to data.H (both triangles) and returned.
// Also leaves the position kinematics and the composite inertias data.Ic in data.
const Eigen::MatrixXd& crba(const Model& model, Data& data, ConstVecRef q);

}  // namespace stuntman::fs
