// Everything a run writes into its output folder: VTK frames with a .pvd
// series, CSV time series and the per-particle records. Every file is
// written atomically (temporary name, then rename), so a reader never sees a
// half-written file and an interrupted run leaves complete files behind.
#pragma once
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grist/io/csv_table.hpp"
#include "grist/core/vec3.hpp"
#include "grist/io/pvd_writer.hpp"

namespace grist {

class Simulation;
class BinaryWriter;
class BinaryReader;

class OutputWriter {
 public:
  /// `resuming`: continue a run from a checkpoint (keep the files written so far).
  OutputWriter(const Simulation& sim, std::filesystem::path directory, bool resuming);
  /// Frame counter, .pvd series and CSV rows so far: part of the checkpoint.
  void save(BinaryWriter& w) const;
  void restore(BinaryReader& r);
  /// Record one output interval: VTK frame, series rows, particle records.
  void frame();
  /// Write the CSV series to disk (also done at most every few seconds by frame()).
  void flush();
  const std::filesystem::path& directory() const { return dir_; }
  int frames() const { return frames_; }

 private:
  void writeVtk();
  void writeParticleRecords();
  void writeBodyRecords();
  bool wants(const std::string& series) const;
  void removeStaleOutput();
  void writeWalls(const std::string& name);

  const Simulation& sim_;
  std::filesystem::path dir_;
  PvdSeries particlesPvd_, bodiesPvd_, wallsPvd_;
  std::vector<Vec3> wallVerts_;         ///< triangles of all walls, reference pose
  std::vector<std::int64_t> wallOf_;    ///< wall index of each triangle
  std::map<std::string, std::unique_ptr<CsvTable>> tables_;
  std::string particlesLong_;  ///< the single particles.csv, when that layout is chosen
  int frames_ = 0;
  std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace grist
