// Simulation members for walls: candidate lists (analytic surfaces and mesh
// triangles, in the wall's reference frame), wall poses over time,
// force-driven walls, and per-wall force, torque, power, work and processed
// mass.
#include <algorithm>
#include <limits>

#include "grist/core/parallel.hpp"
#include "grist/measure/measurement_set.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {
constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();
}

void Simulation::buildWallCandidates(const std::vector<std::uint32_t>* oldToNew) {
  ParticleStore& P = particles_;
  WallContactList& W = wallContacts_;
  // Histories of the old list, keyed by (particle, surface, triangle) in the new order.
  struct Saved {
    std::uint32_t particle, surface, triangle;
    ContactHistory h;
    Vec3 point;  // the mesh hand-over compares it with the next contact point
  };
  std::vector<Saved> saved;
  for (std::uint32_t i = 0; i + 1 < W.start.size(); ++i) {
    const std::uint32_t ni = oldToNew ? (*oldToNew)[i] : i;
    if (ni == kGone) continue;
    for (std::uint32_t k = W.start[i]; k < W.start[i + 1]; ++k)
      if (!W.history[k].empty()) saved.push_back({ni, W.surface[k], W.triangle[k], W.history[k], W.point[k]});
  }
  const std::uint32_t m = static_cast<std::uint32_t>(P.size());
  const std::uint32_t ns = static_cast<std::uint32_t>(surfaces_.size());
  auto scan = [&](std::uint32_t i, auto&& emit, std::vector<std::uint32_t>& tris) {
    SurfaceHit hit;
    const double reach = P.radius[i] + listSkin_;
    for (std::uint32_t s = 0; s < ns; ++s) {
      const SurfaceRef& ref = surfaces_[s];
      const WallState& ws = walls_[ref.wall];
      if (ref.mesh) {
        ref.mesh->candidates(ws.moving ? ws.pose.applyInverse(P.position[i]) : P.position[i], reach, tris);
        for (std::uint32_t t : tris) emit(s, t);
      } else if (wallSurfaceHit(ref, ws, P.position[i], reach, hit)) {
        emit(s, WallContactList::kNoTriangle);
      }
    }
  };
  std::vector<std::uint32_t> count(m + 1, 0);
#pragma omp parallel if (worthThreads(m))
  {
    std::vector<std::uint32_t> tris;
#pragma omp for schedule(static)
    for (std::uint32_t i = 0; i < m; ++i) {
      std::uint32_t c = 0;
      scan(i, [&](std::uint32_t, std::uint32_t) { ++c; }, tris);
      count[i + 1] = c;
    }
  }
  W.start.assign(m + 1, 0);
  for (std::uint32_t i = 0; i < m; ++i) W.start[i + 1] = W.start[i] + count[i + 1];
  W.surface.resize(W.start[m]);
  W.triangle.resize(W.start[m]);
#pragma omp parallel if (worthThreads(m))
  {
    std::vector<std::uint32_t> tris;
#pragma omp for schedule(static)
    for (std::uint32_t i = 0; i < m; ++i) {
      std::uint32_t k = W.start[i];
      scan(
          i,
          [&](std::uint32_t s, std::uint32_t t) {
            W.surface[k] = s;
            W.triangle[k++] = t;
          },
          tris);
    }
  }
  W.resize(W.surface.size());
  for (const auto& r : saved)
    for (std::uint32_t k = W.start[r.particle]; k < W.start[r.particle + 1]; ++k)
      if (W.surface[k] == r.surface && W.triangle[k] == r.triangle) {
        W.history[k] = r.h;
        W.point[k] = r.point;
      }
  for (auto& w : walls_) w.poseAtBuild = w.pose;
  wallContactsOf_.assign(m, 0);
}

bool Simulation::touchesWall(const Vec3& c, double r) const {
  SurfaceHit hit;
  std::vector<MeshHit> hits;
  for (const auto& s : surfaces_) {
    const WallState& ws = walls_[s.wall];
    if (s.mesh) {
      s.mesh->query(ws.moving ? ws.pose.applyInverse(c) : c, r, hits);
      for (const auto& h : hits)
        if (h.distance < r) return true;
    } else if (wallSurfaceHit(s, ws, c, r, hit) && hit.distance < r) {
      return true;
    }
  }
  return false;
}

Vec3 Simulation::wallAxis(int w) const {
  const Wall& wall = scenario_.walls[w];
  if (wall.driven) return wall.driven->axis;
  if (wall.motion.isStatic() || walls_[w].stageStart < 0) return {};
  return wall.motion.axis(time_ - walls_[w].stageStart);
}

double Simulation::wallTravel(int w) const {
  const WallState& s = walls_[w];
  if (scenario_.walls[w].driven) return s.travel;
  // A rotation's angle, else how far the reference origin has moved.
  const double angle = 2 * std::acos(std::min(1.0, std::abs(s.pose.rotation.w)));
  return angle > 0 ? angle : norm(s.pose.translation);
}

void Simulation::beginStage(const std::string& name) {
  if (measurements_) measurements_->stageBegun(name);
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if (scenario_.walls[w].motionStage == name && walls_[w].stageStart < 0) walls_[w].stageStart = time_;
}

void Simulation::moveWalls(double t) {
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = scenario_.walls[w];
    WallState& s = walls_[w];
    if (wall.driven) {
      s.pose = WallPose{Quat{}, wall.driven->axis * s.travel};
      s.velocity = WallVelocity{wall.driven->axis * s.speed, {}, s.pose.translation};
      continue;
    }
    if (s.stageStart < 0) continue;  // its stage has not begun: at rest in the reference pose
    // Motion times count from the start of its stage.
    const double local = t - s.stageStart;
    if (!wall.motion.isStatic()) {
      s.pose = wall.motion.pose(local);
      s.velocity = wall.motion.velocity(local);
    }
    if (wall.motion.hasConveyor()) s.surfaceVelocity = wall.motion.surfaceVelocity(local);
  }
}

void Simulation::driveWallsFirstHalf() {
  const double h = 0.5 * dt_;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const auto& d = scenario_.walls[w].driven;
    if (!d || walls_[w].stageStart < 0) continue;  // at rest until its motion_stage begins
    WallState& s = walls_[w];
    if (d->servo) {
      // Speed proportional to the force error (the particles' reaction along
      // -axis against the target), capped.
      const double reaction = -dot(s.force, d->axis);
      s.speed = std::clamp(d->servoGain * (d->targetForce - reaction), -d->maxSpeed, d->maxSpeed);
    } else {
      s.speed += h * s.drivenForce / d->mass;
      if (d->maxSpeed > 0) s.speed = std::clamp(s.speed, -d->maxSpeed, d->maxSpeed);
    }
    s.travel += dt_ * s.speed;
  }
}

void Simulation::driveWallsSecondHalf() {
  const double h = 0.5 * dt_;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const auto& d = scenario_.walls[w].driven;
    if (!d) continue;
    WallState& s = walls_[w];
    // Newton along the axis: external force, weight, and the particles' push
    // (kept up to date before its stage too, so the first kick has it).
    s.drivenForce = d->externalForce + (d->gravity ? d->mass * dot(scenario_.gravity, d->axis) : 0.0) +
                    dot(s.force, d->axis);
    if (d->servo || s.stageStart < 0) continue;  // at rest until its motion_stage begins
    s.speed += h * s.drivenForce / d->mass;
    if (d->maxSpeed > 0) s.speed = std::clamp(s.speed, -d->maxSpeed, d->maxSpeed);
  }
}

void Simulation::accountWalls() {
  const std::size_t n = particles_.size(), nw = walls_.size();
  if (nw == 0) return;
  clearWallTally();
  // A multi-sphere body's elements share its "touched" bits: one thread.
  const long long blocks = static_cast<long long>(reductionBlocks(n));
#pragma omp parallel for schedule(static) if (!rigid_ && worthThreads(n))
  for (long long b = 0; b < blocks; ++b) {
    const std::size_t i0 = static_cast<std::size_t>(b) * kReductionBlock;
    tallyWallContacts(i0, std::min(n, i0 + kReductionBlock), wallTally_.data() + static_cast<std::size_t>(b) * nw);
  }
  finishWallAccounting();
}

void Simulation::clearWallTally() {
  wallTally_.assign(reductionBlocks(particles_.size()) * walls_.size(), WallTally{});
}

void Simulation::tallyWallContacts(std::size_t i0, std::size_t i1, WallTally* perWall) {
  const WallContactList& W = wallContacts_;
  ParticleStore& P = particles_;
  for (std::size_t i = i0; i < i1; ++i)
    for (std::uint32_t k = W.start[i]; k < W.start[i + 1]; ++k) {
      const Vec3& f = W.force[k];  // on the particle
      if (f.x == 0 && f.y == 0 && f.z == 0) continue;
      const int w = surfaces_[W.surface[k]].wall;
      const WallState& s = walls_[w];
      WallTally& t = perWall[w];
      t.force -= f;
      t.torque -= cross(W.point[k] - s.velocity.point, f);
      t.power += dot(f, wallVelocityAt(s, W.point[k]));
      const std::uint64_t bit = std::uint64_t{1} << (w & 63);
      if (rigid_) {
        const std::uint32_t b = P.body[i];
        if (!(bodies_.touched[b] & bit)) {
          bodies_.touched[b] |= bit;
          t.massProcessed += bodies_.mass[b];
        }
      } else if (!(P.touched[i] & bit)) {
        P.touched[i] |= bit;
        t.massProcessed += P.mass[i];
      }
    }
}

void Simulation::finishWallAccounting() {
  const std::size_t nw = walls_.size();
  for (auto& s : walls_) {
    s.force = s.torque = Vec3{};
    s.power = 0;
  }
  for (std::size_t b = 0; b * nw < wallTally_.size(); ++b)
    for (std::size_t w = 0; w < nw; ++w) {
      const WallTally& t = wallTally_[b * nw + w];
      WallState& s = walls_[w];
      s.force += t.force;
      s.torque += t.torque;
      s.power += t.power;
      s.massProcessed += t.massProcessed;
    }
  // Trapezoidal rule over the step.
  for (auto& s : walls_) {
    s.work += 0.5 * (s.power + s.lastPower) * dt_;
    s.lastPower = s.power;
  }
}

}  // namespace grist
