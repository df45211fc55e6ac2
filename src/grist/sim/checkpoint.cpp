// Checkpoint and restart. The file holds a description of the scenario
// parts that shaped the state (ScenarioDigest, so an extended scenario can
// resume and a changed one is refused), then the complete state between two
// steps: particles in memory order with their positions at the last
// neighbour build, bodies, contact and wall histories in list order, wall
// poses and driven-wall state, insertion progress with its random streams,
// the stage runner and the output counters with each series file's length.
// Every struct is written field by field (checkpoint_fields.hpp). On restart the neighbour
// list is rebuilt from the stored build positions, which reproduces it
// exactly, so the continued run is bit-identical to an uninterrupted one.
//
// Format (docs/checkpoint.md): "GRISTCKP", u32 version, u32 0, u64 FNV-1a
// hash of the scenario text (for information: the digest decides), u64
// payload length, u64 FNV-1a of the payload, then the payload. Written to a
// temporary name, fsynced and renamed.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "grist/io/atomic_file.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/scenario/scenario_digest.hpp"
#include "grist/io/yaml_reader.hpp"
#include "grist/measure/measurement_set.hpp"
#include "grist/sim/breakage_process.hpp"
#include "grist/sim/checkpoint_fields.hpp"
#include "grist/sim/inserter.hpp"
#include "grist/sim/output_writer.hpp"
#include "grist/sim/scenario_changes.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {
constexpr char kMagic[8] = {'G', 'R', 'I', 'S', 'T', 'C', 'K', 'P'};
constexpr std::uint32_t kVersion = kCheckpointVersion;
constexpr std::size_t kHeader = kCheckpointHeaderBytes;

volatile std::sig_atomic_t gStop = 0;
extern "C" void onStopSignal(int) { gStop = 1; }

template <class T>
void restoreVec(BinaryReader& r, std::vector<T>& v, std::size_t expected, const char* what) {
  v = readArray<T>(r, fieldBytes<T>());
  if (v.size() != expected) r.fail(fmt::format("{} of {} entries where {} were expected", what, v.size(), expected));
}

// A store's arrays in its forEachArray order: the first sets the count, the
// others must match expected(multiSphereOnly, count). Returns the count.
template <class Store, class Expected>
std::size_t restoreStore(BinaryReader& r, Store& s, Expected&& expected) {
  std::size_t count = 0;
  bool first = true;
  auto one = [&](const char* name, auto& v, bool multiSphereOnly = false) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if (first) {
      v = readArray<T>(r, fieldBytes<T>());
      count = v.size();
      first = false;
    } else {
      restoreVec(r, v, expected(multiSphereOnly, count), name);
    }
  };
  Store::forEachArray(s, one);
  return count;
}
}  // namespace

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}
bool stopRequested() { return gStop != 0; }

std::string Simulation::outputDirectory() const {
  return options_.outputDirectory.empty() ? scenario_.output.directory : options_.outputDirectory;
}

std::string Simulation::checkpointBytes() const {
  BinaryWriter w;
  {  // What shaped the state, read first on restore (scenario_changes.hpp).
    StoredScenario stored;
    stored.digest = digestScenario(scenario_.source);
    for (std::size_t k = 0; k < stored.digest.inserts.size(); ++k)
      stored.insertBegun.push_back(k < scenario_.inserts.size() && inserter_->begun(k, time_));
    stored.domainLo = domainLo_;
    stored.domainHi = domainHi_;
    BinaryWriter id;
    stored.save(id);
    w.str(id.bytes());
  }
  const ParticleStore& P = particles_;
  w.pod(time_);
  w.pod<std::int64_t>(steps_);
  w.pod(dt_);
  w.pod<std::int64_t>(rebuilds_);
  w.pod<std::int64_t>(removed_);
  w.pod<std::int64_t>(nextId_);
  w.pod(removedMass_);
  w.pod(kinetic_);
  ParticleStore::forEachArray(P, [&](const char*, const auto& v, bool) { writeArray(w, v); });
  writeArray(w, positionAtBuild_);
  if (breakage_) writeArray(w, radiusAtBuild_);
  BodyStore::forEachArray(bodies_, [&](const char*, const auto& v) { writeArray(w, v); });
  bonds_.save(w);  // before the pair histories: which pairs the list leaves out
  {
    // Whole histories (the format's one record per pair, whatever the list keeps).
    std::vector<ContactHistory> pairHistories(neighbors_.pairs());
    for (std::size_t p = 0; p < pairHistories.size(); ++p) pairHistories[p] = neighbors_.historyAt(p);
    writeArray(w, pairHistories);
  }
  writeArray(w, wallContacts_.start);
  writeArray(w, wallContacts_.surface);
  writeArray(w, wallContacts_.triangle);
  writeArray(w, wallContacts_.history);
  writeArray(w, wallContacts_.point);  // last contact points: the mesh hand-over reads them
  writeArray(w, walls_);
  inserter_->save(w);
  const RunState& rs = runState_;
  w.pod<std::uint64_t>(rs.stage);
  w.pod<std::uint8_t>(rs.stageBegun ? 1 : 0);
  w.pod(rs.stageStart);
  w.pod<std::uint8_t>(rs.armed ? 1 : 0);
  w.pod<std::int64_t>(rs.nextFrame);
  w.pod<std::int64_t>(rs.lastFrameStep);
  w.pod(rs.nextCheckpoint);
  w.str(rs.stagesDone);
  w.pod(rs.frameInterval);
  w.pod(rs.checkpointInterval);
  // The output counters: of the open folder, or restored and not yet reopened.
  if (output_) {
    w.pod<std::uint8_t>(1);
    output_->progress().save(w);
  } else if (resumeOutput_) {
    w.pod<std::uint8_t>(1);
    resumeOutput_->save(w);
  } else {
    w.pod<std::uint8_t>(0);
  }
  measurements_->save(w);  // what each measurement has taken and recorded
  w.pod<std::uint8_t>(breakage_ ? 1 : 0);
  if (breakage_) breakage_->save(w);  // fracture energies, damage, events, relaxing fragments

  const std::string& payload = w.bytes();
  BinaryWriter h;
  for (char c : kMagic) h.pod(c);
  h.pod(kVersion);
  h.pod<std::uint32_t>(0);
  h.pod(fnv1a64(scenario_.source.data(), scenario_.source.size()));
  h.pod<std::uint64_t>(payload.size());
  // Over the header so far and the payload: a flipped byte anywhere is caught.
  h.pod(fnv1a64(payload.data(), payload.size(), fnv1a64(h.bytes().data(), h.bytes().size())));
  return h.bytes() + payload;
}

std::string Simulation::writeCheckpoint() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(outputDirectory()) / "checkpoints";
  ensureDirectory(dir);
  const fs::path file = dir / fmt::format("checkpoint_{:012d}.grist", steps_);
  // The series on disk first: the checkpoint records their lengths, and a
  // resume cuts them back to those (a file shorter than that is refused).
  if (output_) output_->flush(true);
  writeFileAtomic(file, checkpointBytes());
  // Keep the newest `keep`; older ones go only after the new one is safely renamed.
  std::vector<fs::path> all;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".grist" && e.path().filename().string().rfind("checkpoint_", 0) == 0)
      all.push_back(e.path());
  std::sort(all.begin(), all.end());
  const auto keep = static_cast<std::size_t>(std::max(1, scenario_.output.checkpoint.keep));
  for (std::size_t k = 0; k + keep < all.size(); ++k) fs::remove(all[k]);
  return file.string();
}

std::string Simulation::newestCheckpoint() const {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(outputDirectory()) / "checkpoints";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "";
  std::vector<fs::path> all;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".grist") all.push_back(e.path());
  std::sort(all.begin(), all.end());
  return all.empty() ? "" : all.back().string();
}

void Simulation::checkRestoredBodies(const BinaryReader& r) const {
  const ParticleStore& P = particles_;
  const BodyStore& B = bodies_;
  if (!(std::isfinite(time_) && time_ >= 0) || steps_ < 0 || rebuilds_ < 0 || removed_ < 0 || nextId_ < 0)
    r.fail("a clock or counter out of range (negative or not finite)");
  // The time step is derived from the scenario, whose text the header matched.
  if (dt_ != derived_.timestep)
    r.fail(fmt::format("a time step of {} s where the scenario gives {} s", dt_, derived_.timestep));
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  // Spheres (multi-sphere centres of mass) outside the domain are removed at
  // each build, and a sphere moves less than half the skin between builds;
  // anything a domain's width outside is corrupt (and would overflow the
  // cell index).
  const Vec3 span = domainHi_ - domainLo_;
  const Vec3 lo = domainLo_ - span, hi = domainHi_ + span;
  auto inBox = [&](const Vec3& x) {
    return x.x >= lo.x && x.y >= lo.y && x.z >= lo.z && x.x <= hi.x && x.y <= hi.y && x.z <= hi.z;
  };
  const double rMax = 0.5 * maxDiameter_ * (1 + 1e-12);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!(positive(P.radius[i]) && P.radius[i] <= rMax))
      r.fail(fmt::format("sphere {}: radius {} m outside (0, {}] m, the templates' largest", i, P.radius[i], rMax));
    if (!positive(P.mass[i]) || !positive(P.invMass[i]) || !positive(P.inertia[i]) || !positive(P.invInertia[i]))
      r.fail(fmt::format("sphere {}: a mass or inertia that is not positive and finite", i));
    if (!inBox(positionAtBuild_[i]) || !inBox(P.position[i]))
      r.fail(fmt::format("sphere {}: a position outside the domain", i));
    if (!isFinite(P.velocity[i]) || !isFinite(P.omega[i]) || !isFinite(P.force[i]) || !isFinite(P.torque[i]) ||
        (rigid_ && !isFinite(P.offset[i])))
      r.fail(fmt::format("sphere {}: a velocity, force or offset that is not finite", i));
  }
  for (std::size_t b = 0; b < B.size(); ++b) {
    const Quat& q = B.orientation[b];
    if (!positive(B.mass[b]) || !positive(B.invMass[b]) || !isFinite(B.position[b]) || !isFinite(B.velocity[b]) ||
        !isFinite(B.angularMomentum[b]) || !isFinite(B.omega[b]) || !isFinite(B.force[b]) || !isFinite(B.torque[b]) ||
        !(std::abs(q.norm() - 1) < 1e-6))
      r.fail(fmt::format("body {}: a mass, pose or velocity out of range (or not a unit orientation)", b));
    for (int a = 0; a < 3; ++a)
      if (!positive(B.inertia[b][a]) || !positive(B.invInertia[b][a]))
        r.fail(fmt::format("body {}: a principal moment that is not positive and finite", b));
  }
}

void Simulation::restoreCheckpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(SourceLocation{path, 0, "(checkpoint)"}, "a readable checkpoint file", "a file that cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  restoreCheckpointBytes(ss.str(), path);
}

void Simulation::restoreCheckpointBytes(const std::string& bytes, const std::string& what) {
  BinaryReader head(bytes.data(), bytes.size(), what);
  if (bytes.size() < kHeader) head.fail(fmt::format("a file of {} bytes, shorter than the header", bytes.size()));
  for (char c : kMagic)
    if (head.pod<char>() != c) head.fail("a file that is not a grist checkpoint (bad magic)");
  const auto version = head.pod<std::uint32_t>();
  if (version != kVersion)
    head.fail(fmt::format("format version {} (this grist reads version {} only; finish the run with the grist that "
                          "wrote it, or start it again)",
                          version, kVersion));
  head.pod<std::uint32_t>();
  head.pod<std::uint64_t>();  // the scenario text's hash: the digest in the payload decides what may change
  const auto length = head.pod<std::uint64_t>();
  const auto sum = head.pod<std::uint64_t>();
  if (length != bytes.size() - kHeader)
    head.fail(fmt::format("a payload of {} bytes where the header says {} (truncated?)", bytes.size() - kHeader, length));
  const char* payload = bytes.data() + kHeader;
  if (fnv1a64(payload, length, fnv1a64(bytes.data(), kHeader - 8)) != sum)
    head.fail("a checksum mismatch: the file is corrupt");

  BinaryReader r(payload, length, what);
  StoredScenario stored;
  {
    const std::string block = r.str();
    BinaryReader id(block.data(), block.size(), what);
    stored = StoredScenario::load(id);
  }
  const std::vector<bool> keepInsert = compareScenario(stored, digestScenario(scenario_.source), r);
  // Derived parameters, walls and the grid as for a new run, without
  // inserting: the particles all come from the checkpoint.
  setupDone_ = false;
  prepare();
  if (!(domainLo_ == stored.domainLo) || !(domainHi_ == stored.domainHi))
    r.fail(fmt::format("a checkpoint of a different scenario: domain changed since it was written (the domain "
                       "derived from the walls and insert regions is now {} to {}, was {} to {}; give "
                       "simulation.domain to add an insertion outside it)",
                       yamlList(domainLo_), yamlList(domainHi_), yamlList(stored.domainLo), yamlList(stored.domainHi)));
  ParticleStore& P = particles_;
  time_ = r.pod<double>();
  steps_ = r.pod<std::int64_t>();
  dt_ = r.pod<double>();
  rebuilds_ = r.pod<std::int64_t>();
  removed_ = r.pod<std::int64_t>();
  nextId_ = r.pod<std::int64_t>();
  removedMass_ = r.pod<double>();
  if (!(std::isfinite(removedMass_) && removedMass_ >= 0)) r.fail("a removed mass out of range");
  kinetic_ = r.pod<double>();
  // Every array has as many entries as the first (ids); multi-sphere-only
  // ones are empty in a run of spheres.
  const std::size_t n = restoreStore<ParticleStore>(r, P, [&](bool multiSphereOnly, std::size_t count) {
    return multiSphereOnly && !rigid_ ? 0 : count;
  });
  restoreVec(r, positionAtBuild_, n, "build positions");
  if (breakage_) {
    restoreVec(r, radiusAtBuild_, n, "build radii");
    for (double x : radiusAtBuild_)
      if (!(x > 0 && std::isfinite(x))) r.fail("a build radius that is not positive");
  }
  BodyStore& B = bodies_;
  const std::size_t nb = restoreStore<BodyStore>(r, B, [](bool, std::size_t count) { return count; });
  for (std::uint32_t b : P.body)
    if (b >= nb) r.fail("a sphere whose body index is out of range");
  for (int t : P.templateId)
    if (t < 0 || static_cast<std::size_t>(t) >= scenario_.templates.size()) r.fail("a template index out of range");
  for (int m : P.material)
    if (m < 0 || m >= materialCount_) r.fail("a material index out of range");
  checkRestoredBodies(r);
  bonds_.load(r, scenario_.templates, nextId_);

  // The neighbour list from the positions it was built at: same order, same pairs.
  cellOfParticle_.resize(n);
  std::vector<std::uint32_t> cells(n), order;
  for (std::size_t i = 0; i < n; ++i) cells[i] = grid_.cellOf(positionAtBuild_[i]);
  grid_.sortByCell(cells, order, cellStart_);
  for (std::size_t i = 0; i < n; ++i) {
    if (order[i] != i) r.fail("particles not in the order of their last neighbour build");
    cellOfParticle_[i] = cells[i];
  }
  buildNeighborList(grid_, cellStart_, cellOfParticle_, positionAtBuild_, breakage_ ? radiusAtBuild_ : P.radius,
                    listSkin_, neighbors_, rigid_ ? P.body.data() : nullptr);
  neighbors_.skipApart = options_.skipApart > 0;  // until the next rebuild chooses
  if (rigid_) indexBodyElements();
  if (!bonds_.empty()) {
    // The pairs left out at the last build, as stored (a bond that broke
    // since stays out until the pending rebuild).
    bonds_.index(P.id, time_);
    dropPairs(neighbors_, bonds_.exclusions(false));
  }
  {
    std::vector<ContactHistory> pairHistories;
    restoreVec(r, pairHistories, neighbors_.pairs(), "pair histories");
    for (std::size_t p = 0; p < pairHistories.size(); ++p)
      if (!neighbors_.setHistory(p, pairHistories[p]))
        r.fail("a pair history with a rolling spring or loading history that none of the run's contact models keeps");
  }
  WallContactList& W = wallContacts_;
  restoreVec(r, W.start, n + 1, "wall candidate offsets");
  if (W.start.front() != 0 || !std::is_sorted(W.start.begin(), W.start.end()))
    r.fail("wall candidate offsets that do not start at 0 and grow");
  const std::size_t nw = W.start.back();
  restoreVec(r, W.surface, nw, "wall candidates");
  restoreVec(r, W.triangle, nw, "wall triangles");
  restoreVec(r, W.history, nw, "wall histories");
  restoreVec(r, W.point, nw, "wall contact points");
  for (const Vec3& p : W.point)
    if (!isFinite(p)) r.fail("a wall contact point that is not finite");
  for (std::size_t k = 0; k < nw; ++k) {
    if (W.surface[k] >= surfaces_.size()) r.fail("a wall surface index out of range");
    const MeshIndex* mesh = surfaces_[W.surface[k]].mesh;
    if (mesh ? W.triangle[k] >= mesh->triangleCount() : W.triangle[k] != WallContactList::kNoTriangle)
      r.fail("a wall candidate's triangle index out of range");
  }
  W.force.assign(nw, Vec3{});
  W.normal.assign(nw, Vec3{});
  W.distance.assign(nw, 0.0);
  W.active.assign(nw, 0);
  restoreVec(r, walls_, scenario_.walls.size(), "walls");
  for (const WallState& w : walls_) {
    // (readWallState refuses a moving flag other than 0 or 1.)
    const bool finite = isFinite(w.pose.translation) && std::abs(w.pose.rotation.norm() - 1) < 1e-6 &&
                        isFinite(w.poseAtBuild.translation) && std::abs(w.poseAtBuild.rotation.norm() - 1) < 1e-6 &&
                        isFinite(w.velocity.linear) && isFinite(w.velocity.angular) && isFinite(w.velocity.point) &&
                        isFinite(w.surfaceVelocity) && std::isfinite(w.stageStart) && std::isfinite(w.travel) &&
                        std::isfinite(w.speed) && std::isfinite(w.drivenForce) && std::isfinite(w.work) &&
                        std::isfinite(w.massProcessed);
    if (!finite) r.fail("a wall state out of range (a pose that is not rigid, or values not finite)");
  }
  inserter_->restore(r, keepInsert);
  RunState& rs = runState_;
  rs.stage = r.pod<std::uint64_t>();
  rs.stageBegun = r.pod<std::uint8_t>() != 0;
  rs.stageStart = r.pod<double>();
  rs.armed = r.pod<std::uint8_t>() != 0;
  rs.nextFrame = r.pod<std::int64_t>();
  rs.lastFrameStep = r.pod<std::int64_t>();
  rs.nextCheckpoint = r.pod<double>();
  rs.stagesDone = r.str();
  rs.frameInterval = r.pod<double>();
  rs.checkpointInterval = r.pod<double>();
  if (!std::isfinite(rs.stageStart) || !std::isfinite(rs.nextCheckpoint) || !std::isfinite(rs.frameInterval) ||
      !std::isfinite(rs.checkpointInterval) || rs.nextFrame < 0)
    r.fail("a stage runner or output clock out of range");
  if (rs.stage > stored.digest.stages.size()) r.fail("a stage index beyond the checkpoint scenario's stages");
  if (!rs.stagesDone.empty() && !nlohmann::json::accept(rs.stagesDone)) r.fail("a finished-stage list that is not JSON");
  reconcileStages(r, stored.digest);
  // A changed output or checkpoint interval counts on from now.
  const double tNow = time_ + 0.5 * dt_;
  if (scenario_.output.interval != rs.frameInterval && scenario_.output.interval > 0)
    rs.nextFrame = static_cast<long long>(std::floor(tNow / scenario_.output.interval)) + 1;
  const double ci = scenario_.output.checkpoint.interval;
  if (ci != rs.checkpointInterval && ci > 0) rs.nextCheckpoint = (std::floor(tNow / ci) + 1) * ci;
  rs.frameInterval = scenario_.output.interval;
  rs.checkpointInterval = ci;
  pairContactsOf_.assign(n, 0);
  wallContactsOf_.assign(n, 0);
  needRebuild_ = bonds_.pendingRebuild;
  resumeOutput_.reset();
  if (r.pod<std::uint8_t>()) resumeOutput_ = std::make_unique<OutputProgress>(OutputProgress::load(r));
  measurements_->load(r);
  if ((r.pod<std::uint8_t>() != 0) != (breakage_ != nullptr))
    r.fail("a checkpoint of a different scenario: breakage switched on or off since it was written");
  if (breakage_) breakage_->load(r);
  if (!r.atEnd()) r.fail("bytes after the end of the state");
  resumedFrom_ = what;
  setupDone_ = true;
}

}  // namespace grist
