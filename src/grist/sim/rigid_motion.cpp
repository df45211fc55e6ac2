// Step loop for multi-sphere bodies. The contact loops are the sphere ones
// (they act on elements); around them: kick-drift of the bodies with the DLM
// rotation, element poses from the body poses, element forces reduced to
// body force and torque about the centre of mass (seed 002 eq. (10)-(11)),
// and the closing kick.
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "grist/core/parallel.hpp"
#include "grist/integrate/rigid_rotation.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

void Simulation::placeElements(std::size_t first) {
  ParticleStore& P = particles_;
  const BodyStore& B = bodies_;
  const long long n = static_cast<long long>(P.size());
#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(n)))
  for (long long e = static_cast<long long>(first); e < n; ++e) {
    const std::uint32_t b = P.body[e];
    const Vec3 arm = B.orientation[b].rotate(P.offset[e]);
    P.position[e] = B.position[b] + arm;
    P.velocity[e] = B.velocity[b] + cross(B.omega[b], arm);
    P.omega[e] = B.omega[b];
  }
}

void Simulation::firstHalfRigid() {
  BodyStore& B = bodies_;
  const long long nb = static_cast<long long>(B.size());
  const double h = 0.5 * dt_;
#pragma omp parallel for schedule(static) if (worthThreads(static_cast<std::size_t>(nb)))
  for (long long b = 0; b < nb; ++b) {
    B.velocity[b] += B.force[b] * (h * B.invMass[b]);
    B.angularMomentum[b] += B.torque[b] * h;
    B.position[b] += B.velocity[b] * dt_;
    freeRotation(B.orientation[b], B.angularMomentum[b], B.invInertia[b], dt_);
    B.omega[b] = B.angularVelocity(static_cast<std::size_t>(b));
  }
  // New element poses; the same displacement checks as for spheres.
  ParticleStore& P = particles_;
  const long long n = static_cast<long long>(P.size());
  const double half2 = 0.25 * skin_ * skin_;
  long long firstBad = std::numeric_limits<long long>::max();
  bool moved = false;
#pragma omp parallel for schedule(static) reduction(min : firstBad) reduction(|| : moved) if (worthThreads(static_cast<std::size_t>(n)))
  for (long long e = 0; e < n; ++e) {
    const std::uint32_t b = P.body[e];
    const Vec3 arm = B.orientation[b].rotate(P.offset[e]);
    const Vec3 x = B.position[b] + arm;
    const double r = P.radius[e];
    if (!(norm2(x - P.position[e]) < r * r)) firstBad = std::min(firstBad, e);
    P.position[e] = x;
    P.velocity[e] = B.velocity[b] + cross(B.omega[b], arm);
    P.omega[e] = B.omega[b];
    if (norm2(x - positionAtBuild_[e]) > half2) moved = true;
  }
  if (firstBad != std::numeric_limits<long long>::max()) {
    blowUpIndex_ = firstBad;
    checkBlowUp();
  }
  if (moved) needRebuild_ = true;
}

void Simulation::indexBodyElements() {
  BodyStore& B = bodies_;
  const ParticleStore& P = particles_;
  const std::size_t nb = B.size();
  B.elementStart.assign(nb + 1, 0);
  for (std::uint32_t b : P.body) ++B.elementStart[b + 1];
  for (std::size_t b = 0; b < nb; ++b) B.elementStart[b + 1] += B.elementStart[b];
  B.elements.resize(P.size());
  std::vector<std::uint32_t> fill(B.elementStart.begin(), B.elementStart.end() - 1);
  for (std::uint32_t e = 0; e < P.size(); ++e) B.elements[fill[P.body[e]]++] = e;
}

void Simulation::reduceToBodies() {
  BodyStore& B = bodies_;
  const ParticleStore& P = particles_;
  const long long nb = static_cast<long long>(B.size());
  const Vec3 g = scenario_.gravity;
#pragma omp parallel for schedule(static) if (worthThreads(P.size()))
  for (long long b = 0; b < nb; ++b) {
    Vec3 f = g * B.mass[b], t;
    for (std::uint32_t k = B.elementStart[b]; k < B.elementStart[b + 1]; ++k) {
      const std::uint32_t e = B.elements[k];
      f += P.force[e];
      // Element torque is about its own centre; move it to the centre of mass.
      t += P.torque[e] + cross(P.position[e] - B.position[b], P.force[e]);
    }
    B.force[b] = f;
    B.torque[b] = t;
  }
}

void Simulation::secondHalfRigid() {
  BodyStore& B = bodies_;
  const std::size_t nb = B.size();
  const double h = 0.5 * dt_;
  const std::size_t blocks = reductionBlocks(nb);
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(static) if (worthThreads(nb))
  for (std::size_t k = 0; k < blocks; ++k) {
    double s = 0;
    for (std::size_t b = k * kReductionBlock; b < std::min(nb, (k + 1) * kReductionBlock); ++b) {
      B.velocity[b] += B.force[b] * (h * B.invMass[b]);
      B.angularMomentum[b] += B.torque[b] * h;
      B.omega[b] = B.angularVelocity(b);
      const Vec3 r = B.rotationalEnergyByAxis(b);
      s += 0.5 * B.mass[b] * norm2(B.velocity[b]) + r.x + r.y + r.z;
    }
    partial[k] = s;
  }
  kinetic_ = 0;
  for (double p : partial) kinetic_ += p;
  placeElements(0);  // element velocities at full step, for output and the next contact pass
}

Energies Simulation::bodyEnergies() const {
  const BodyStore& B = bodies_;
  Energies e;
  for (std::size_t b = 0; b < B.size(); ++b) {
    e.translational += 0.5 * B.mass[b] * norm2(B.velocity[b]);
    const Vec3 r = B.rotationalEnergyByAxis(b);
    e.rotationalByAxis += r;
    e.rotational += r.x + r.y + r.z;
    e.potential -= B.mass[b] * dot(scenario_.gravity, B.position[b]);
  }
  return e;
}

long long Simulation::bodyIndexOf(std::int64_t id) const {
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    if (bodies_.id[b] == id) return static_cast<long long>(b);
  return -1;
}

}  // namespace grist
