#include "engine/sph_density.hpp"

#include <omp.h>

#include "engine/errors.hpp"
#include "engine/pair_loop.hpp"
#include "engine/scene.hpp"
#include "engine/sph_setup.hpp"

namespace mdsph {

ParamSchema SPHDensity::schema() {
  return {p_choice("mode", "continuity", {"continuity", "summation"},
                   "continuity equation or summation density")};
}

SPHDensity::SPHDensity(const ParamTable& p)
    : Engine(p), summation_(p.get_string("mode") == "summation") {}

void SPHDensity::declare(FieldAccess& access) const {
  access.reads("position");
  access.reads("velocity");
  access.reads("mass");
  access.reads("kind");
  access.reads("neighbors");
  access.writes("density");
}

void SPHDensity::setup(Scene& scene) {
  kernel_ = sph::scene_kernel(scene, name());
  auto& rho = scene.particles.get<double>("density");
  const auto& kind = scene.particles.kind();
  for (std::size_t i = 0; i < rho.size(); ++i)
    if (kind[i] == int(Kind::SPH)) rho[i] = scene.sph.rho0;
}

void SPHDensity::step(Scene& scene) {
  if (!summation_ && scene.initial_pass) return;  // no time has elapsed
  auto& ps = scene.particles;
  auto& rho = ps.get<double>("density");
  const auto& m = ps.m();
  const auto& v = ps.v();
  const int* kind = ps.kind().data();
  const int threads = omp_get_max_threads();
  const double rc2 = kernel_.support() * kernel_.support();
  const sph::KernelTable k(kernel_);
  std::vector<double> acc(ps.size(), 0.0);
  ScatterBuffer<double> buf(acc, threads);
  if (summation_) {
    for_each_pair(scene.neighbors, ps.x(), rc2, threads,
                  [&](int t, std::size_t i, std::size_t j, const Vec3&, double r2) {
                    if (kind[i] != 1 || kind[j] != 1) return;
                    const double w = k.w(std::sqrt(r2));
                    double* a = buf.for_thread(t);
                    a[i] += m[j] * w;
                    a[j] += m[i] * w;
                  });
    buf.reduce();
    const double w0 = k.w(0.0);
    for (std::size_t i = 0; i < rho.size(); ++i)
      if (kind[i] == 1) rho[i] = acc[i] + m[i] * w0;
    return;
  }
  for_each_pair(scene.neighbors, ps.x(), rc2, threads,
                [&](int t, std::size_t i, std::size_t j, const Vec3& dx, double r2) {
                  if (kind[i] != 1 || kind[j] != 1) return;
                  // (v_i - v_j).grad_i W_ij is the same for i and j (both factors flip).
                  const double term = (v[i] - v[j]).dot(k.grad(dx, std::sqrt(r2)));
                  double* a = buf.for_thread(t);
                  a[i] += m[j] * term;
                  a[j] += m[i] * term;
                });
  buf.reduce();
  const double dt = scene.dt;
  for (std::size_t i = 0; i < rho.size(); ++i)
    if (kind[i] == 1) {
      rho[i] += dt * acc[i];
      if (!(rho[i] > 0))
        throw NumericalError(name(), scene.step, ps.id()[i],
                             "density became " + std::to_string(rho[i]) + " amu/Å³");
    }
}

}  // namespace mdsph
