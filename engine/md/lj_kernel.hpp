// The AVX-512 Lennard-Jones pair loop of LJForce (docs/physics.md §8.5), with the scalar loop
// (central_pair_forces, pair_loop.hpp) as the fallback: lj_kernel_available() is false in a build
// without AVX-512F, and LJForce then uses the scalar loop only.
//
// It walks the same half Verlet list as central_pair_forces (rows by i, each pair once, Newton's
// third law) with the same OpenMP split (parallel_ranges); each thread accumulates into its own
// force array, and the arrays are added to the particles' forces in thread order afterwards, so
// results are reproducible for a given thread count. The unshifted part of a row (nearly all
// pairs of a large box) is done 8 partners at a time:
//   - positions come from a padded copy (x, y, z, 0) per particle, made once per step: the 8
//     partners' quadruples are loaded (one 256-bit load each) and transposed in registers to
//     x, y, z vectors. (Hardware gathers, 3 per 8 partners, cost more than the whole pair term
//     on the machine this was tuned on, an AMD EPYC with AVX-512.)
//   - r2, the cutoff mask, 1/r2, fpair and fpair * x_ij, 8 wide; the force on i is summed in
//     vector lanes over the row.
//   - the 8 pair forces are transposed back to quadruples and subtracted from the partners' padded
//     force quadruples (one 256-bit load, subtract, store each), in list order. Plain stores of
//     the same width as the later loads let the next rows' loads of the same partner be forwarded
//     from the store buffer; masked or scattered stores of unpadded (x, y, z) triples are not, and
//     were slower than the scalar loop.
// Partners seen through a periodic image (9 % of the pairs of the 32,000-atom benchmark crystal,
// all pairs of a box shorter than two cutoffs) are done one at a time as in the scalar loop, into
// the same padded forces: a row's image part is short, and putting it into the 8-wide chunks
// (with the shift added to the partner's quadruple) measured slower. One at a time also adds up
// repeated partners (several images of one atom in a small box, or i itself) in list order.
// Per-atom energy and virial (on demand) are computed in the same vectors and scattered one
// partner at a time.
//
// Where the time goes (perf, 32,000-atom crystal): the multiplications waiting for the vector
// division, and the register transposes; the scalar loop instead waits for one scalar division
// per pair.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "engine/core/particle_store.hpp"
#include "engine/md/lj_pair.hpp"
#include "engine/neighbor/neighbor_list.hpp"
#include "engine/neighbor/pair_loop.hpp"
#include "engine/neighbor/thread_range.hpp"

namespace mdsph {

// Buffers of the vectorised kernel, kept between steps (resized only when the particle count or
// the thread count changes): padded positions and each thread's padded forces.
struct LJWorkspace {
  std::vector<double> x4;                   // 4 n: x, y, z, 0
  std::vector<std::vector<double>> force4;  // per thread, 4 n
};

struct LJOutputs {
  std::vector<Vec3>& force;       // the pair forces are added to it
  ScatterBuffer<double>& energy;  // used when kEnergy
  ScatterBuffer<Sym6>& stress;    // used when kVirial
  double wscale;                  // per-atom stress: -1 / (2 Omega)
};

#if defined(__AVX512F__)

// GCC 12's AVX-512 intrinsics (_mm512_shuffle_f64x2, _mm512_reduce_add_pd, ...) pass an
// uninitialised "undefined" vector as the unused source of their masked builtins, and
// -Wmaybe-uninitialized reports it in the header once inlined; there is nothing uninitialised
// here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

constexpr bool lj_kernel_available() {
  return true;
}

namespace lj_detail {

// 8 padded quadruples (x, y, z, w) at q[0..7] -> vectors of x, y, z.
inline void load_transposed(const double* const q[8], __m512d& x, __m512d& y, __m512d& z) {
  const __m512i t1 = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);
  const __m512i t2 = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);
  auto two = [](const double* a, const double* b) {  // (a | b)
    return _mm512_shuffle_f64x2(_mm512_castpd256_pd512(_mm256_loadu_pd(a)),
                                _mm512_castpd256_pd512(_mm256_loadu_pd(b)), 0x44);
  };
  const __m512d a = two(q[0], q[1]), b = two(q[2], q[3]), c = two(q[4], q[5]), d = two(q[6], q[7]);
  const __m512d p = _mm512_permutex2var_pd(a, t1, b);  // x0-3 y0-3
  const __m512d r = _mm512_permutex2var_pd(c, t1, d);  // x4-7 y4-7
  const __m512d s = _mm512_permutex2var_pd(a, t2, b);  // z0-3 w0-3
  const __m512d u = _mm512_permutex2var_pd(c, t2, d);  // z4-7 w4-7
  x = _mm512_shuffle_f64x2(p, r, 0x44);
  y = _mm512_shuffle_f64x2(p, r, 0xEE);
  z = _mm512_shuffle_f64x2(s, u, 0x44);
}

// Vectors x, y, z -> quadruples (x_c, y_c, z_c, 0), two per 512-bit register: q[c / 2] holds
// lanes c and c + 1 in its lower and upper half.
inline void transpose_to_quads(__m512d x, __m512d y, __m512d z, __m512d q[4]) {
  const __m512i t1 = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);
  const __m512i t2 = _mm512_setr_epi64(2, 6, 10, 14, 3, 7, 11, 15);
  const __m512d zero = _mm512_setzero_pd();
  const __m512d p = _mm512_shuffle_f64x2(x, y, 0x44), r = _mm512_shuffle_f64x2(x, y, 0xEE);
  const __m512d s = _mm512_shuffle_f64x2(z, zero, 0x44), u = _mm512_shuffle_f64x2(z, zero, 0xEE);
  q[0] = _mm512_permutex2var_pd(p, t1, s);
  q[1] = _mm512_permutex2var_pd(p, t2, s);
  q[2] = _mm512_permutex2var_pd(r, t1, u);
  q[3] = _mm512_permutex2var_pd(r, t2, u);
}

// Lower and upper 256 bits. Not with _mm512_castpd512_pd256 or _mm512_extractf64x4_pd, nor
// _mm512_insertf64x4 above: GCC 12 warns (-Wmaybe-uninitialized) about the undefined source
// operand these use internally. The memcpy compiles to a register rename.
inline __m256d lower_half(__m512d v) {
  __m256d h;
  std::memcpy(&h, &v, sizeof h);
  return h;
}
inline __m256d upper_half(__m512d v) {
  return lower_half(_mm512_shuffle_f64x2(v, v, 0xEE));
}

}  // namespace lj_detail

// kFilter: only pairs of two MD atoms (kind 0) interact; rows of other particles are skipped.
template <bool kEnergy, bool kVirial, bool kFilter>
void lj_pair_forces_simd(const NeighborList& list, const std::vector<Vec3>& x, const int* kind,
                         const LJPair& p, int threads, LJWorkspace& ws, LJOutputs out) {
  using namespace lj_detail;
  threads = std::max(threads, 1);
  const std::size_t n = list.rows(), np = x.size();
  ws.x4.resize(4 * np);
  ws.force4.resize(std::size_t(threads));
  {
    double* x4 = ws.x4.data();
    const Vec3* xv = x.data();
    parallel_for(np, threads, [&](std::size_t j) {
      x4[4 * j] = xv[j][0];
      x4[4 * j + 1] = xv[j][1];
      x4[4 * j + 2] = xv[j][2];
      x4[4 * j + 3] = 0.0;
    });
  }
  const std::int32_t* partner = list.partner.data();
  const std::int32_t* image = list.image.data();
  const std::size_t* row = list.row.data();
  const std::size_t* shifted = list.shifted.data();
  const double* x4 = ws.x4.data();
  const Vec3* shift = list.shift.data();
  const LJPair pair = p;
  const double wscale = out.wscale;
  parallel_row_ranges(row, n, threads, [&](int t, std::size_t i0, std::size_t i1) {
    auto& f4v = ws.force4[std::size_t(t)];
    f4v.assign(4 * np, 0.0);  // no allocation once sized
    double* f4 = f4v.data();
    double* en = kEnergy ? out.energy.for_thread(t) : nullptr;
    Sym6* st = kVirial ? out.stress.for_thread(t) : nullptr;
    const __m512d rc2 = _mm512_set1_pd(pair.rc2), lj1 = _mm512_set1_pd(pair.lj1),
                  lj2 = _mm512_set1_pd(pair.lj2), lj3 = _mm512_set1_pd(pair.lj3),
                  lj4 = _mm512_set1_pd(pair.lj4), half_offset = _mm512_set1_pd(0.5 * pair.offset),
                  half = _mm512_set1_pd(0.5), one = _mm512_set1_pd(1.0),
                  ws_v = _mm512_set1_pd(wscale);
    const __m512d zero = _mm512_setzero_pd();
    for (std::size_t i = i0; i < i1; ++i) {
      if constexpr (kFilter)
        if (kind[i] != 0) continue;
      const __m512d xi = _mm512_set1_pd(x4[4 * i]), yi = _mm512_set1_pd(x4[4 * i + 1]),
                    zi = _mm512_set1_pd(x4[4 * i + 2]);
      __m512d ax = zero, ay = zero, az = zero, ae = zero;
      Sym6 wi = Sym6::Zero();
      // Unshifted partners, 8 at a time (the last chunk of a row padded with i itself, masked).
      const std::size_t split = shifted[i];
      for (std::size_t k = row[i]; k < split; k += 8) {
        const std::size_t m = std::min<std::size_t>(8, split - k);
        std::size_t j[8];
        const double* q[8];
        if (m == 8) {
          for (std::size_t c = 0; c < 8; ++c) j[c] = std::size_t(partner[k + c]);
        } else {
          for (std::size_t c = 0; c < 8; ++c) j[c] = c < m ? std::size_t(partner[k + c]) : i;
        }
        for (std::size_t c = 0; c < 8; ++c) q[c] = x4 + 4 * j[c];
        __m512d xj, yj, zj;
        load_transposed(q, xj, yj, zj);
        const __m512d dx = _mm512_sub_pd(xi, xj), dy = _mm512_sub_pd(yi, yj),
                      dz = _mm512_sub_pd(zi, zj);
        __mmask8 valid = __mmask8((1u << m) - 1);
        if constexpr (kFilter) {
          unsigned bits = 0;
          for (std::size_t c = 0; c < m; ++c) bits |= unsigned(kind[j[c]] == 0) << c;
          valid &= __mmask8(bits);
        }
        const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
        const __mmask8 in = _mm512_mask_cmp_pd_mask(valid, r2, rc2, _CMP_LT_OQ);
        const __m512d r2inv = _mm512_maskz_div_pd(in, one, r2);
        const __m512d r6inv = _mm512_mul_pd(_mm512_mul_pd(r2inv, r2inv), r2inv);
        const __m512d fp =
            _mm512_maskz_mul_pd(in, _mm512_mul_pd(r6inv, _mm512_fmsub_pd(lj1, r6inv, lj2)), r2inv);
        const __m512d gx = _mm512_mul_pd(fp, dx), gy = _mm512_mul_pd(fp, dy),
                      gz = _mm512_mul_pd(fp, dz);
        ax = _mm512_add_pd(ax, gx);
        ay = _mm512_add_pd(ay, gy);
        az = _mm512_add_pd(az, gz);
        __m512d quads[4];
        transpose_to_quads(gx, gy, gz, quads);
        auto sub4 = [&](std::size_t c) {
          double* fj = f4 + 4 * j[c];
          const __m256d g = (c & 1) ? upper_half(quads[c / 2]) : lower_half(quads[c / 2]);
          _mm256_storeu_pd(fj, _mm256_sub_pd(_mm256_loadu_pd(fj), g));
        };
        if (m == 8) {
          for (std::size_t c = 0; c < 8; ++c) sub4(c);
        } else {
          for (std::size_t c = 0; c < m; ++c) sub4(c);
        }
        if constexpr (kEnergy) {
          // Half of phi(r) - offset to each atom of the pair.
          const __m512d e = _mm512_maskz_fmsub_pd(
              in, half, _mm512_mul_pd(r6inv, _mm512_fmsub_pd(lj3, r6inv, lj4)), half_offset);
          ae = _mm512_add_pd(ae, e);
          alignas(64) double tmp[8];
          _mm512_store_pd(tmp, e);
          for (std::size_t c = 0; c < m; ++c) en[j[c]] += tmp[c];
        }
        if constexpr (kVirial) {
          alignas(64) double sx[8], sy[8], sz[8], wf[8];
          _mm512_store_pd(sx, dx);
          _mm512_store_pd(sy, dy);
          _mm512_store_pd(sz, dz);
          _mm512_store_pd(wf, _mm512_mul_pd(ws_v, fp));
          for (std::size_t c = 0; c < m; ++c) {
            if (!((in >> c) & 1)) continue;
            Sym6 w;
            w << sx[c] * sx[c], sy[c] * sy[c], sz[c] * sz[c], sx[c] * sy[c], sy[c] * sz[c],
                sx[c] * sz[c];
            w *= wf[c];
            wi += w;
            st[j[c]] += w;
          }
        }
      }
      double fx = _mm512_reduce_add_pd(ax), fy = _mm512_reduce_add_pd(ay),
             fz = _mm512_reduce_add_pd(az), ei = kEnergy ? _mm512_reduce_add_pd(ae) : 0.0;
      // Partners through a periodic image: a few rows near the faces of a large box. One at a
      // time, as in the scalar loop (vectorising them was slower: the rows' image parts are
      // short). A small box may list several images of one partner, or of i itself.
      const double xs = x4[4 * i], ys = x4[4 * i + 1], zs = x4[4 * i + 2];
      for (std::size_t k = split; k < row[i + 1]; ++k) {
        const std::size_t j = std::size_t(partner[k]);
        const Vec3& s = shift[image[k]];
        const double dx = xs - x4[4 * j] - s[0], dy = ys - x4[4 * j + 1] - s[1],
                     dz = zs - x4[4 * j + 2] - s[2];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= pair.rc2) continue;
        if constexpr (kFilter)
          if (kind[j] != 0) continue;
        const double fp = pair.fpair(r2);
        fx += fp * dx;
        fy += fp * dy;
        fz += fp * dz;
        double* fj = f4 + 4 * j;
        fj[0] -= fp * dx;
        fj[1] -= fp * dy;
        fj[2] -= fp * dz;
        if constexpr (kEnergy) {
          const double h = 0.5 * pair.energy(r2);
          ei += h;
          en[j] += h;
        }
        if constexpr (kVirial) {
          Sym6 w;
          w << dx * dx, dy * dy, dz * dz, dx * dy, dy * dz, dx * dz;
          w *= wscale * fp;
          wi += w;
          st[j] += w;
        }
      }
      double* fi = f4 + 4 * i;
      fi[0] += fx;
      fi[1] += fy;
      fi[2] += fz;
      if constexpr (kEnergy) en[i] += ei;
      if constexpr (kVirial) st[i] += wi;
    }
  });
  // Add the threads' forces, in thread order.
  Vec3* f = out.force.data();
  parallel_for(np, threads, [&](std::size_t j) {
    for (int t = 0; t < threads; ++t) {
      const double* q = ws.force4[std::size_t(t)].data() + 4 * j;
      f[j][0] += q[0];
      f[j][1] += q[1];
      f[j][2] += q[2];
    }
  });
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#else  // no AVX-512: LJForce uses the scalar loop

constexpr bool lj_kernel_available() {
  return false;
}

template <bool kEnergy, bool kVirial, bool kFilter>
void lj_pair_forces_simd(const NeighborList&, const std::vector<Vec3>&, const int*, const LJPair&,
                         int, LJWorkspace&, LJOutputs) {}

#endif

}  // namespace mdsph
