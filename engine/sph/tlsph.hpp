// TLSPH: total-Lagrangian SPH solid (Vignjevic et al. 2006; Ganzenmüller 2015 — the formulation of
// LAMMPS MACHDYN smd/tlsph), an alternative to SPHDensity + SPHStress + SPHForce for solids that
// stay coherent. Neighbours, kernel gradients and the gradient correction are taken once, in the
// reference (initial) configuration X; per step, for each SPH particle i:
//
//   M_i = sum_j V_j (X_j - X_i) (x) grad_i W(X_ij),  corrected gradient G_ij = M_i^-T grad_i
//   W(X_ij) F_i = sum_j V_j (x_j - x_i) (x) G_ij     (deformation gradient, exact for linear
//   motions) Fdot_i likewise with v;  L_i = Fdot_i F_i^-1;  J_i = det F_i;  rho_i = rho0 / J_i S_i:
//   Jaumann Hooke + J2 radial return (the same pure functions as SPHStress), p_i = EOS(rho_i) P_i =
//   J_i sigma_i F_i^-T  (first Piola-Kirchhoff) f_i = sum_j V_i V_j (P_i G_ij - P_j G_ji)   (equal
//   and opposite per pair; G_ji = -M_j^-T grad_i W)
//
// plus Ganzenmüller's hourglass control
// (a pair force on the part of x_ij that F_i X_ij does not explain) and optional Monaghan
// viscosity on the current pair separation. Reference kernels have no tensile instability
// (Belytschko et al. 2000): no artificial stress is needed. Pairs are fixed at setup, so the body
// must not fracture or flow far from its reference state.
//
// Graded resolution: particles may carry their own smoothing length (field smoothing_length, set
// by the builders); a pair uses the symmetric h_ij = (h_i + h_j) / 2, so grad_i W_ij = -grad_j
// W_ji and momentum stays exact, and the correction B makes F exact for linear fields across a
// level step. Multiple time stepping (mts = true): each particle's "element" (its stress and the
// forces it exerts on its reference neighbours) is evaluated every s_i steps, s_i a power of two
// from its CFL limit and no larger than any neighbour's; its forces are applied as impulses of
// s_i dt to both partners of each pair (impulse r-RESPA: the Integrator kicks with the force
// array, which then holds sum_g s_g f_g), so every impulse is equal and opposite.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/tensor.hpp"
#include "engine/material/solid.hpp"
#include "engine/neighbor/pair_list.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/sph/artificial_terms.hpp"
#include "engine/sph/sph_kernel.hpp"
#include "engine/sph/sph_setup.hpp"

namespace mdsph {

class TLSPH : public Engine {
 public:
  static constexpr const char* kDoc =
      "Total-Lagrangian SPH solid (stress and forces in one engine, instead of SPHDensity + "
      "SPHStress + SPHForce): deformation gradient F from reference-configuration neighbours "
      "with the kernel gradient correction, Jaumann Hooke + J2 radial return on L = dF/dt F^-1, "
      "forces from the first Piola-Kirchhoff stress, hourglass control (hourglass, "
      "Ganzenmueller 2015) and optional Monaghan viscosity (alpha, beta). Takes the material "
      "table of SPHStress. Writes density = rho0/det F, pressure, stress. Stops with exit 3 when "
      "det F <= 0 or dt exceeds the SPH limit.";
  static ParamSchema schema();
  explicit TLSPH(const ParamTable& p);

  void declare(FieldAccess& access) const override;
  void setup(Scene& scene) override;
  void step(Scene& scene) override;
  // Renumbers the partners of the reference pairs; the pairs keep their order and per-pair data,
  // so every sum runs in the same order as without the reorder.
  void reordered(Scene& scene, const std::vector<std::int32_t>& new_index_of_old) override;
  std::vector<std::string> plan_notes(const Scene& scene) const override;
  void finish(Scene& scene) override;

  const material::J2Material& material() const { return solid_.j2; }
  // Deformation gradient and velocity gradient (1/ps) of each particle at the last step: the
  // store's fields `deformation_gradient` and `velocity_gradient` (identity and zero for atoms).
  const std::vector<Mat3>& deformation_gradient() const { return *F_; }
  const std::vector<Mat3>& velocity_gradient() const { return *L_; }
  std::size_t reference_pairs() const { return ref_.size(); }

  // Rebuilds the reference pairs from the fields `reference_position` and `kind` alone (the box
  // must be the one at setup): setup calls it after writing the reference configuration, and a
  // restart with the fields restored would call it to get the same pairs in the same order.
  void rebuild_reference_pairs(const Scene& scene);

 private:
  void build_reference(Scene& scene);
  void index_rows(std::size_t n);
  void build_uniform_pairs(const Scene& scene);        // one neighbour list, the sph{} h
  void build_graded_pairs(const Scene& scene);         // one neighbour list per pair of levels
  void build_atom_pairs(const Scene& scene);           // atom_partners: the (SPH, atom) pairs
  void choose_strides(Scene& scene);                   // mts: the element strides s_i at setup
  void strides_from_levels();                          // mts: s_i from the particles' levels
  bool adapt_strides(Scene& scene);                    // mts: levels from the speeds (see .cpp)
  int rest_level(double h, const Scene& scene) const;  // mts: the level at rest, the cap
  void index_schedule(const Scene& scene);             // mts: pair strides, rows sorted by stride
  template <bool kMts>
  void pass(Scene& scene);  // the step (kMts: multiple time stepping)

  material::SolidMaterial solid_;
  bool midpoint_ = true;
  double hourglass_ = 0.0;
  sph::ArtificialTerms terms_;  // Monaghan viscosity only (no artificial stress)
  sph::TimeStepGuard guard_;
  sph::Kernel kernel_;
  // Derived cache, rebuilt exactly from the field `reference_position` (rebuild_reference_pairs):
  // reference pairs (i < j or images), each once: X = X_j + image shift - X_i (Å), grad_i W(X)
  // (1/Å⁴), W(X) (1/Å³).
  ReferencePairs ref_;
  std::vector<std::size_t> ref_row_;  // pairs of particle i: ref_row_[i] .. ref_row_[i + 1]
  std::vector<double> hg_weight_, grad_norm_;  // per reference pair: W/|X|^2 (1/Å⁵), |grad W|
  std::size_t n_ref_ = 0;                      // particle count at setup
  // atom_partners: the atoms within 2h of an SPH particle in the reference configuration are
  // neighbours of its deformation gradient (kinematics only: the forces between them are the
  // bridge's), so that F at an MD-SPH interface is a centred estimate, not a one-sided one.
  // Pairs (i the SPH particle, j the atom) in row order, X and grad_i W as ref_; atom_volume_
  // the atom's reference volume m / rho0 (Å³).
  bool atom_partners_ = false;
  ReferencePairs atom_ref_;
  std::vector<double> atom_volume_;
  // Graded resolution: whether any particle's h differs from the sph{} h, and then h_ij per pair.
  bool graded_ = false;
  std::vector<double> pair_h_;
  std::vector<double>* h_ = nullptr;  // field smoothing_length (Å)
  // Multiple time stepping.
  bool mts_ = false;
  long max_stride_ = 16;
  double mts_cfl_ = 0.25;
  bool adapt_ = true;                           // adapt_strides
  std::vector<int>* stride_ = nullptr;          // field time_stride: s_i of each particle's element
  std::vector<int>* level_ = nullptr;           // field time_level: the stride i's own limit allows
  long stride_changes_ = 0, last_logged_ = -1;  // sync steps with a change; the last logged
  std::vector<int> pair_stride_;  // per pair: min(s_i, s_j), the steps it is needed at
  // Rows (and elements) in ascending order of their smallest stride; the ones due at a step are
  // a prefix (strides are powers of two): due_rows_[k] of them at a step that is a multiple of
  // 2^k and of no higher power.
  std::vector<std::int32_t> row_order_, elem_order_;
  std::vector<std::size_t> due_rows_, due_elems_;
  bool unit_stride_ = false;  // some element is on stride 1 (its rate from the velocities)
  // The evolving per-particle state lives in the store (resolved at setup): reference volume
  // (Å³), B = M^-1, F, dF/dt, L, and A = P B^T (so P G = A grad W).
  std::vector<Vec3>* X_ = nullptr;
  std::vector<double>* V0_ = nullptr;
  std::vector<Mat3>*B_ = nullptr, *F_ = nullptr, *Fdot_ = nullptr, *L_ = nullptr, *A_ = nullptr;
  // Per-step scratch, kept so that a step allocates nothing: the uncorrected sums of F and
  // dF/dt, the per-thread copies of the scatters.
  std::vector<Mat3> Fraw_, Fdraw_;
  ScatterScratch<Mat3> scratch_mat_[2];
  ScatterScratch<Vec3> scratch_vec_;
};

}  // namespace mdsph
