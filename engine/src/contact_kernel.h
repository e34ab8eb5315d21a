// Internal interface of the dispatched bead kernels (contact_kernel.cpp), used by System.
// Plain pointers and strides only, so that the kernels do not depend on System's private types:
// an evaluation point is 8 doubles (x, y, z, 0, vx, vy, vz, 0; 64-byte aligned), a force
// record 4 doubles (x, y, z, 0; 32-byte aligned).
#pragma once

#include <cstdint>
#include <string>

namespace bp::kernel {

struct ContactArgs {
  const uint32_t* start = nullptr;  ///< CSR row offsets of the half list
  const uint32_t* nbr = nullptr;    ///< j of each pair
  const uint8_t* img = nullptr;     ///< image code of each pair
  const double* pt = nullptr;       ///< evaluation points, 8 doubles per bead
  double* f = nullptr;              ///< this part's force buffer, 4 doubles per bead
  const double (*S)[4] = nullptr;   ///< image shifts by code (x, y, z, 0)
  const double (*V)[4] = nullptr;   ///< image velocities by code (x, y, z, 0)
  uint32_t rowBegin = 0, rowEnd = 0;
  double elastic = 0, viscous = 0;  ///< ContactLaw coefficients
  bool clamp = false;               ///< ContactLaw::clampTensile
};

struct ContactOut {
  double s[6] = {0, 0, 0, 0, 0, 0};  ///< Σ F_ij ⊗ r_ij: xx, yy, zz, xy, xz, yz
  uint64_t contacts = 0;
};

using ContactFn = void (*)(const ContactArgs&, ContactOut&);

/// The Highway kernel for a resolved path name (see simd.h); nullptr for "scalar".
ContactFn contactKernel(const std::string& path);

}  // namespace bp::kernel
