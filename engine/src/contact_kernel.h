// Internal interface of the dispatched bead kernels, used by System: the contact kernel
// (contact_kernel.cpp) and the Gear predictor and corrector passes (gear_kernel.cpp).
// Plain pointers and strides only, so that the kernels do not depend on System's private types:
// a position or velocity record is 4 doubles (x, y, z, 0; 32-byte aligned), and so is a force
// record.
#pragma once

#include <cstdint>
#include <string>

namespace bp::kernel {

struct ContactArgs {
  const uint32_t* start = nullptr;  ///< CSR row offsets of the half list
  const uint32_t* nbr = nullptr;    ///< j of each pair
  const uint8_t* img = nullptr;     ///< image code of each pair
  const double* pos = nullptr;      ///< positions at the evaluation point, 4 doubles per bead
  const double* vel = nullptr;      ///< velocities at the evaluation point, 4 doubles per bead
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

/// The Highway target (HWY_AVX3, HWY_AVX2, HWY_SSE4) of a resolved path name compiled into
/// this build; 0 for "scalar".
int64_t targetOf(const std::string& path);

/// The Highway kernel for a resolved path name (see simd.h); nullptr for "scalar".
ContactFn contactKernel(const std::string& path);

/// The beads [b, e) of one part for the Gear passes of a step (System::kinematicsRange and
/// System::reduceRange are the scalar references).
struct GearArgs {
  double* s[3] = {};   ///< scaled positions (Gear x0), per axis
  double* s1[3] = {};  ///< Δt ṡ
  double* s2[3] = {};  ///< Δt²/2 s̈
  double* s3[3] = {};  ///< Δt³/6 s⃛
  const double* sb[3] = {};  ///< scaled positions at the last list build
  double* pos = nullptr;     ///< out (predict pass): real positions, 4 doubles per bead
  double* vel = nullptr;     ///< out (predict pass): real velocities, 4 doubles per bead
  double* const* fbuf = nullptr;  ///< in (correct pass): the parts' force buffers, zeroed on reading
  int buffers = 0;
  double* force = nullptr;   ///< out (correct pass): net forces, 4 doubles per bead
  double L[3] = {}, Ldot[3] = {};
  double idt = 0, shearRate = 0, halfDt2 = 0;
  double iL[3] = {};         ///< 1 / (m L_α)
  uint32_t b = 0, e = 0;
};

/// Sums of the fluctuating velocities ṽ over the beads, in bead order: Σṽ_α, Σṽ_α ṽ_β
/// (xx, yy, zz, xy, xz, yz).
struct KinematicOut {
  double u[3] = {0, 0, 0};
  double uu[6] = {0, 0, 0, 0, 0, 0};
};
/// Largest |F|² and largest squared displacement since the list build.
struct CorrectorOut {
  double force2 = 0, disp2 = 0;
};

/// Predictor (if predict) then r = L s, v = L ṡ + L̇ s and the ṽ sums.
using PredictFn = void (*)(const GearArgs&, bool predict, KinematicOut&);
/// Sum of the force buffers, then (if correct) the corrector and the displacement check.
using CorrectFn = void (*)(const GearArgs&, bool correct, CorrectorOut&);

struct GearKernels {
  PredictFn predict = nullptr;
  CorrectFn correct = nullptr;
};
/// The Highway Gear passes for a resolved path name; nullptrs for "scalar".
GearKernels gearKernels(const std::string& path);

}  // namespace bp::kernel
