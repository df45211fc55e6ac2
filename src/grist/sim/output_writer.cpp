#include "grist/sim/output_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "grist/io/atomic_file.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/io/vtk_writer.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {
constexpr double kFlushSeconds = 5.0;
const char* kParticleHeader = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n";
const char* kBodyHeader = "id,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n";

void appendParticle(std::string& s, const ParticleStore& P, std::size_t i, const double* time) {
  if (time) s += fmt::format("{},", *time);
  const Vec3 &x = P.position[i], &v = P.velocity[i], &w = P.omega[i];
  s += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", P.id[i], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z,
                   P.radius[i]);
}
}  // namespace

OutputWriter::OutputWriter(const Simulation& sim, std::filesystem::path directory, const OutputProgress* resumeFrom)
    : sim_(sim), dir_(std::move(directory)), lastFlush_(std::chrono::steady_clock::now()) {
  ensureDirectory(dir_);
  lock_ = std::make_unique<FolderLock>(dir_);  // before anything in the folder is touched
  if (!resumeFrom) removeStaleOutput();
  else resumeSeries_ = resumeFrom->seriesBytes;
  const Scenario& s = sim.scenario();
  std::map<std::string, CsvTable> tables;
  if (wants("energy")) {
    std::vector<std::string> cols = {"time", "kinetic_translational", "kinetic_rotational", "potential", "total"};
    // Multi-sphere: the rotational part about each principal axis, in
    // ascending order of moment (axis 1 is the symmetry axis of a prolate
    // grain; seed 004 Fig. 5).
    if (sim.rigidBodies())
      cols.insert(cols.end(), {"rotational_axis_1", "rotational_axis_2", "rotational_axis_3"});
    tables.emplace("energy", CsvTable(cols));
  }
  if (wants("contacts"))
    tables.emplace("contacts", CsvTable({"time", "particles", "particle_particle", "particle_wall",
                                         "contacts_per_particle", "neighbor_pairs"}));
  if (wants("bonds"))
    tables.emplace("bonds", CsvTable({"time", "bonds_initial", "bonds_intact", "bonds_broken", "fragments"}));
  if (wants("walls")) {
    std::vector<std::string> cols = {"time"};
    for (const auto& w : s.walls) {
      for (const char* c : {"fx", "fy", "fz", "torque_axis", "power", "work", "mass_processed"})
        cols.push_back(w.name + "_" + c);
      if (w.isMoving()) cols.push_back(w.name + "_travel");  // Simulation::wallTravel
    }
    tables.emplace("walls", CsvTable(cols));
  }
  for (auto& [name, table] : tables) {
    auto file = openSeries(name + ".csv", table.header(), resumeFrom);
    series_.emplace(name, Series{std::move(table), std::move(file)});
  }
  if (wants("particles")) {
    if (s.output.particlesLayout == "single")
      particlesLong_ = openSeries("particles.csv", std::string("time,") + (sim.rigidBodies() ? kBodyHeader : kParticleHeader),
                                  resumeFrom);
    else ensureDirectory(dir_ / "particles");
  }
  if (resumeFrom) {
    frames_ = static_cast<int>(resumeFrom->frames);
    PvdSeries* pvd[4] = {&particlesPvd_, &bodiesPvd_, &wallsPvd_, &bondsPvd_};
    for (int k = 0; k < 4; ++k)
      for (const auto& [t, f] : resumeFrom->pvd[k]) pvd[k]->add(t, f);
  }
  if (s.output.vtk) {
    ensureDirectory(dir_ / "vtk");
    // Walls do not move in this version: one file for the whole run.
    // Walls in their reference pose, tessellated once; moving walls are
    // written per frame in their current pose (walls.pvd), static ones once.
    for (std::size_t w = 0; w < s.walls.size(); ++w)
      for (const auto& t : tessellate(s.walls[w], sim.domainMin(), sim.domainMax())) {
        wallVerts_.insert(wallVerts_.end(), {t.a, t.b, t.c});
        wallOf_.push_back(static_cast<std::int64_t>(w));
      }
    bool moving = false;
    for (const auto& w : s.walls) moving = moving || w.isMoving();
    if (!moving) writeWalls("walls.vtp");
  }
}

void OutputWriter::writeWalls(const std::string& name) {
  std::vector<Vec3> verts(wallVerts_.size());
  std::vector<std::array<std::int64_t, 3>> tris(wallOf_.size());
  for (std::size_t k = 0; k < wallOf_.size(); ++k) {
    const WallState& ws = sim_.wallState(static_cast<int>(wallOf_[k]));
    for (std::size_t c = 0; c < 3; ++c) {
      const Vec3& v = wallVerts_[3 * k + c];
      verts[3 * k + c] = ws.moving ? ws.pose.apply(v) : v;
    }
    const auto b = static_cast<std::int64_t>(3 * k);
    tris[k] = {b, b + 1, b + 2};
  }
  writeFileAtomic(dir_ / "vtk" / name, vtkTriangles(verts, tris, {VtkArray{"wall", 1, {}, wallOf_}}));
}

void OutputWriter::appendMeasurementRow(const std::string& name, const std::vector<std::string>& columns,
                                        const std::vector<double>& row) {
  const std::string key = "measurements/" + name;
  auto it = series_.find(key);
  if (it == series_.end()) {
    ensureDirectory(dir_ / "measurements");
    CsvTable table(columns);
    OutputProgress resume;
    resume.seriesBytes = resumeSeries_;
    auto file = openSeries(key + ".csv", table.header(), resumeSeries_.empty() ? nullptr : &resume);
    it = series_.emplace(key, Series{std::move(table), std::move(file)}).first;
  }
  it->second.file->append(it->second.table.formatRow(row));
}

void OutputWriter::writeMeasurementFile(const std::string& name, const std::string& content) {
  ensureDirectory(dir_ / "measurements");
  writeFileAtomic(dir_ / "measurements" / name, content);
}

std::unique_ptr<AppendFile> OutputWriter::openSeries(const std::string& name, const std::string& header,
                                                     const OutputProgress* resumeFrom) {
  if (resumeFrom)
    for (const auto& [file, bytes] : resumeFrom->seriesBytes)
      if (file == name) return std::make_unique<AppendFile>(dir_ / name, bytes);
  // A fresh run, or a series added to the scenario since the checkpoint:
  // written from here on.
  return std::make_unique<AppendFile>(dir_ / name, header);
}

bool OutputWriter::isGristOutput(const std::string& folder, const std::string& name) {
  auto startsEnds = [&](const char* prefix, const char* suffix) {
    const std::string p = prefix, x = suffix;
    return name.size() > p.size() + x.size() && name.rfind(p, 0) == 0 &&
           name.compare(name.size() - x.size(), x.size(), x) == 0;
  };
  if (folder.empty())
    for (const char* n : {"results.json", "run.json", "energy.csv", "contacts.csv", "walls.csv", "particles.csv",
                          "bonds.csv", "particles.pvd", "bodies.pvd", "walls.pvd", "bonds.pvd",
                          "breakage_events.csv"})
      if (name == n) return true;
  if (folder == "vtk")
    return name == "walls.vtp" || startsEnds("particles_", ".vtp") || startsEnds("bodies_", ".vtp") ||
           startsEnds("walls_", ".vtp") || startsEnds("bonds_", ".vtp");
  if (folder == "particles") return startsEnds("particles_", ".csv");
  if (folder == "checkpoints") return startsEnds("checkpoint_", ".grist");
  // A measurement's files are named after it (docs/measurements.md).
  if (folder == "measurements")
    return name.find('/') == std::string::npos && name.rfind(".", 0) != 0 &&
           (startsEnds("", ".csv") || startsEnds("", ".vtp") || startsEnds("", ".vtk"));
  if (folder == "plots") return name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0;  // grist plot
  return false;
}

void OutputWriter::removeStaleOutput() {
  // A fresh run into a folder must not leave an earlier run's frames, series,
  // checkpoints (which --resume would pick up) or results.json looking like
  // this run's. Only grist's own names go (isGristOutput); anything else the
  // user put there stays.
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* sub : {"", "vtk", "particles", "checkpoints", "measurements", "plots"}) {
    const fs::path d = dir_ / sub;
    if (!fs::is_directory(d, ec)) continue;
    std::vector<fs::path> doomed;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.is_regular_file(ec) && isGristOutput(sub, e.path().filename().string())) doomed.push_back(e.path());
    for (const auto& p : doomed) fs::remove(p, ec);
  }
}

bool OutputWriter::wants(const std::string& series) const {
  const auto& v = sim_.scenario().output.series;
  return std::find(v.begin(), v.end(), series) != v.end();
}

void OutputWriter::frame() {
  const Scenario& s = sim_.scenario();
  const double t = sim_.time();
  auto add = [&](std::map<std::string, Series>::iterator it, const std::vector<double>& row) {
    it->second.file->append(it->second.table.formatRow(row));
  };
  if (auto it = series_.find("energy"); it != series_.end()) {
    const Energies e = sim_.energies();
    std::vector<double> row = {t, e.translational, e.rotational, e.potential, e.kinetic() + e.potential};
    if (sim_.rigidBodies())
      row.insert(row.end(), {e.rotationalByAxis.x, e.rotationalByAxis.y, e.rotationalByAxis.z});
    add(it, row);
  }
  if (auto it = series_.find("contacts"); it != series_.end()) {
    const double n = static_cast<double>(sim_.particles().size());
    const double pp = static_cast<double>(sim_.particleContacts());
    add(it, {t, n, pp, static_cast<double>(sim_.wallContacts()), n > 0 ? 2 * pp / n : 0.0,
             static_cast<double>(sim_.pairCandidates())});
  }
  if (auto it = series_.find("walls"); it != series_.end()) {
    std::vector<double> row = {t};
    for (std::size_t w = 0; w < s.walls.size(); ++w) {
      const WallState& ws = sim_.wallState(static_cast<int>(w));
      const Vec3& f = ws.force;
      const double tAxis = dot(ws.torque, sim_.wallAxis(static_cast<int>(w)));
      row.insert(row.end(), {f.x, f.y, f.z, tAxis, ws.power, ws.work, ws.massProcessed});
      if (s.walls[w].isMoving()) row.push_back(sim_.wallTravel(static_cast<int>(w)));
    }
    add(it, row);
  }
  if (auto it = series_.find("bonds"); it != series_.end()) {
    const BondStore& B = sim_.bonds();
    const auto initial = static_cast<double>(B.bonds.size());
    const auto broken = static_cast<double>(B.broken);
    add(it, {t, initial, initial - broken, broken,
             static_cast<double>(B.fragments(sim_.particles(), s.templates).size())});
  }
  if (wants("particles")) writeParticleRecords();
  if (s.output.vtk) writeVtk();
  ++frames_;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - lastFlush_).count() > kFlushSeconds) flush();
}

void OutputWriter::writeBodyRecords() {
  const Scenario& s = sim_.scenario();
  const BodyStore& B = sim_.bodies();
  std::vector<std::size_t> rows;
  if (s.output.particleIds.empty()) {
    for (std::size_t b = 0; b < B.size(); ++b) rows.push_back(b);
    std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return B.id[a] < B.id[b]; });
  } else {
    for (long long id : s.output.particleIds)
      if (const long long b = sim_.bodyIndexOf(id); b >= 0) rows.push_back(static_cast<std::size_t>(b));
  }
  const double t = sim_.time();
  const bool single = s.output.particlesLayout == "single";
  std::string csv = single ? std::string() : fmt::format("# time = {}\n", t) + kBodyHeader;
  std::string& out = csv;
  for (std::size_t b : rows) {
    if (single) out += fmt::format("{},", t);
    const Vec3 &x = B.position[b], &v = B.velocity[b], &w = B.omega[b];
    const Quat& q = B.orientation[b];
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", B.id[b], x.x, x.y, x.z, q.w, q.x, q.y, q.z,
                       v.x, v.y, v.z, w.x, w.y, w.z);
  }
  if (single) particlesLong_->append(csv);
  else writeFileAtomic(dir_ / "particles" / fmt::format("particles_{:06d}.csv", frames_), csv);
}

void OutputWriter::writeParticleRecords() {
  if (sim_.rigidBodies()) {
    writeBodyRecords();
    return;
  }
  const Scenario& s = sim_.scenario();
  const ParticleStore& P = sim_.particles();
  // Records are in id order, whatever the memory order after cell sorting.
  std::vector<std::size_t> rows;
  if (s.output.particleIds.empty()) {
    rows.resize(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) rows[i] = i;
    std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return P.id[a] < P.id[b]; });
  } else {
    for (long long id : s.output.particleIds)
      if (const long long i = sim_.indexOf(id); i >= 0) rows.push_back(static_cast<std::size_t>(i));
  }
  const double t = sim_.time();
  if (s.output.particlesLayout == "single") {
    std::string csv;
    for (std::size_t i : rows) appendParticle(csv, P, i, &t);
    particlesLong_->append(csv);
    return;
  }
  std::string csv = fmt::format("# time = {}\n", t) + kParticleHeader;
  for (std::size_t i : rows) appendParticle(csv, P, i, nullptr);
  writeFileAtomic(dir_ / "particles" / fmt::format("particles_{:06d}.csv", frames_), csv);
}

void OutputWriter::writeVtk() {
  const ParticleStore& P = sim_.particles();
  const std::size_t n = P.size();
  const bool rigid = sim_.rigidBodies();
  // One glyph per sphere; for multi-sphere grains `id` is the body id.
  VtkArray id{rigid ? "body_id" : "id", 1, {}, {}}, radius{"radius", 1, {}, {}}, vel{"velocity", 3, {}, {}},
      omega{"angular_velocity", 3, {}, {}}, force{"force", 3, {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    id.i64.push_back(P.id[i]);
    radius.f64.push_back(P.radius[i]);
    for (int a = 0; a < 3; ++a) {
      vel.f64.push_back(P.velocity[i][a]);
      omega.f64.push_back(P.omega[i][a]);
      // Contact force only: spheres carry gravity in P.force, body elements do not.
      force.f64.push_back(P.force[i][a] - (rigid ? 0.0 : P.mass[i] * sim_.scenario().gravity[a]));
    }
  }
  const std::string name = fmt::format("particles_{:06d}.vtp", frames_);
  writeFileAtomic(dir_ / "vtk" / name, vtkPoints(P.position, {id, radius, vel, omega, force}));
  particlesPvd_.add(sim_.time(), "vtk/" + name);
  writeFileAtomic(dir_ / "particles.pvd", particlesPvd_.str());
  bool moving = false;
  for (const auto& w : sim_.scenario().walls) moving = moving || w.isMoving();
  if (moving) {
    const std::string wname = fmt::format("walls_{:06d}.vtp", frames_);
    writeWalls(wname);
    wallsPvd_.add(sim_.time(), "vtk/" + wname);
    writeFileAtomic(dir_ / "walls.pvd", wallsPvd_.str());
  }
  if (!sim_.bonds().empty()) writeBrokenBonds();
  if (!rigid) return;
  const BodyStore& B = sim_.bodies();
  VtkArray bid{"id", 1, {}, {}}, bvel{"velocity", 3, {}, {}}, bomega{"angular_velocity", 3, {}, {}},
      quat{"orientation", 4, {}, {}}, ax1{"axis_1", 3, {}, {}}, ax2{"axis_2", 3, {}, {}}, ax3{"axis_3", 3, {}, {}};
  for (std::size_t b = 0; b < B.size(); ++b) {
    bid.i64.push_back(B.id[b]);
    const Quat& q = B.orientation[b];
    quat.f64.insert(quat.f64.end(), {q.w, q.x, q.y, q.z});
    const Vec3 a1 = q.axis(0), a2 = q.axis(1), a3 = q.axis(2);
    for (int a = 0; a < 3; ++a) {
      bvel.f64.push_back(B.velocity[b][a]);
      bomega.f64.push_back(B.omega[b][a]);
      ax1.f64.push_back(a1[a]);
      ax2.f64.push_back(a2[a]);
      ax3.f64.push_back(a3[a]);
    }
  }
  const std::string bname = fmt::format("bodies_{:06d}.vtp", frames_);
  writeFileAtomic(dir_ / "vtk" / bname, vtkPoints(B.position, {bid, bvel, bomega, quat, ax1, ax2, ax3}));
  bodiesPvd_.add(sim_.time(), "vtk/" + bname);
  writeFileAtomic(dir_ / "bodies.pvd", bodiesPvd_.str());
}

void OutputWriter::writeBrokenBonds() {
  const BondStore& B = sim_.bonds();
  const ParticleStore& P = sim_.particles();
  std::vector<std::array<Vec3, 2>> lines;
  VtkArray a{"id_a", 1, {}, {}}, b{"id_b", 1, {}, {}}, when{"broken_at", 1, {}, {}}, radius{"bond_radius", 1, {}, {}};
  constexpr std::uint32_t kGone = 0xffffffffu;
  for (std::size_t k = 0; k < B.bonds.size(); ++k) {
    const Bond& bond = B.bonds[k];
    if (!bond.broken || B.indexA(k) == kGone || B.indexB(k) == kGone) continue;  // a sphere that left is not drawn
    lines.push_back({P.position[B.indexA(k)], P.position[B.indexB(k)]});
    a.i64.push_back(bond.a);
    b.i64.push_back(bond.b);
    when.f64.push_back(bond.brokenAt);
    radius.f64.push_back(bond.radius);
  }
  const std::string name = fmt::format("bonds_{:06d}.vtp", frames_);
  writeFileAtomic(dir_ / "vtk" / name, vtkLines(lines, {a, b, when, radius}));
  bondsPvd_.add(sim_.time(), "vtk/" + name);
  writeFileAtomic(dir_ / "bonds.pvd", bondsPvd_.str());
}

OutputProgress OutputWriter::progress() const {
  OutputProgress p;
  p.frames = frames_;
  const PvdSeries* pvd[4] = {&particlesPvd_, &bodiesPvd_, &wallsPvd_, &bondsPvd_};
  for (int k = 0; k < 4; ++k)
    for (std::size_t e = 0; e < pvd[k]->size(); ++e) p.pvd[k].emplace_back(pvd[k]->time(e), pvd[k]->file(e));
  for (const auto& [name, series] : series_) p.seriesBytes.emplace_back(name + ".csv", series.file->length());
  if (particlesLong_) p.seriesBytes.emplace_back("particles.csv", particlesLong_->length());
  return p;
}

void OutputProgress::save(BinaryWriter& w) const {
  w.pod<std::int64_t>(frames);
  for (const auto& list : pvd) {
    w.pod<std::uint64_t>(list.size());
    for (const auto& [t, f] : list) {
      w.pod(t);
      w.str(f);
    }
  }
  w.pod<std::uint64_t>(seriesBytes.size());
  for (const auto& [name, bytes] : seriesBytes) {
    w.str(name);
    w.pod<std::uint64_t>(bytes);
  }
}

OutputProgress OutputProgress::load(BinaryReader& r) {
  OutputProgress p;
  p.frames = r.pod<std::int64_t>();
  if (p.frames < 0 || p.frames > 999999) r.fail("a frame count out of range");
  for (auto& list : p.pvd) {
    const auto n = r.pod<std::uint64_t>();
    if (n > r.remaining() / 16) r.fail("a .pvd series longer than the file");
    for (std::uint64_t k = 0; k < n; ++k) {
      const double t = r.pod<double>();
      std::string f = r.str();
      if (!std::isfinite(t)) r.fail("a .pvd frame time that is not finite");
      list.emplace_back(t, std::move(f));
    }
  }
  const auto ns = r.pod<std::uint64_t>();
  if (ns > r.remaining() / 16) r.fail("a series list longer than the file");
  for (std::uint64_t k = 0; k < ns; ++k) {
    std::string name = r.str();
    // Only grist's own series names: the name becomes a path.
    const bool measurement = name.rfind("measurements/", 0) == 0;
    const std::string folder = measurement ? "measurements" : "";
    const std::string file = measurement ? name.substr(13) : name;
    if (!OutputWriter::isGristOutput(folder, file) || name.size() < 4 || name.substr(name.size() - 4) != ".csv")
      r.fail(fmt::format("a series file '{}' grist does not write", name));
    p.seriesBytes.emplace_back(std::move(name), r.pod<std::uint64_t>());
  }
  return p;
}

void OutputWriter::flush(bool sync) {
  for (const auto& [name, series] : series_) series.file->flush(sync);
  if (particlesLong_) particlesLong_->flush(sync);
  lastFlush_ = std::chrono::steady_clock::now();
}

}  // namespace grist
