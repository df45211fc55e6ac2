// Everything a run writes into its output folder: VTK frames with a .pvd
// series, CSV time series and the per-particle records. Frames are written
// atomically (temporary name, then rename), so a reader never sees a
// half-written one; the CSV series are appended row by row as they are
// produced (docs/output.md), and a checkpoint records their lengths.
#pragma once
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "grist/core/vec3.hpp"
#include "grist/io/append_file.hpp"
#include "grist/io/csv_table.hpp"
#include "grist/io/folder_lock.hpp"
#include "grist/io/pvd_writer.hpp"

namespace grist {

class Simulation;
class BinaryWriter;
class BinaryReader;

/// Where the output of a run stands: the frame counter, the .pvd series and
/// the byte length of each appended series file. Part of the checkpoint.
struct OutputProgress {
  std::int64_t frames = 0;
  std::vector<std::pair<double, std::string>> pvd[4];  ///< particles, bodies, walls, broken bonds
  std::vector<std::pair<std::string, std::uint64_t>> seriesBytes;  ///< file name, length
  void save(BinaryWriter& w) const;
  static OutputProgress load(BinaryReader& r);
};

class OutputWriter {
 public:
  /// Locks the folder (FolderLock). `resumeFrom`: continue a run from a
  /// checkpoint (series files cut back to its lengths, then appended to);
  /// null: a fresh run, which first removes what an earlier run wrote there.
  OutputWriter(const Simulation& sim, std::filesystem::path directory, const OutputProgress* resumeFrom);
  OutputProgress progress() const;
  /// Record one output interval: VTK frame, series rows, particle records.
  void frame();
  /// Hand the appended series to the OS (also done every few seconds by
  /// frame()); `sync`: and to the disk (before a checkpoint records their lengths).
  void flush(bool sync = false);
  /// Let another run write the folder (the run is over).
  void releaseLock() { lock_.reset(); }
  const std::filesystem::path& directory() const { return dir_; }
  int frames() const { return frames_; }
  /// A measurement's series measurements/<name>.csv: opened with its header
  /// on first use (or cut back to the checkpoint's length), then appended to.
  void appendMeasurementRow(const std::string& name, const std::vector<std::string>& columns,
                            const std::vector<double>& row);
  /// A measurement's whole file measurements/<name>, written atomically.
  void writeMeasurementFile(const std::string& name, const std::string& content);

  /// Names a fresh run removes from its folder: grist's own, nothing else (docs/output.md).
  static bool isGristOutput(const std::string& folder, const std::string& name);

 private:
  void writeVtk();
  void writeParticleRecords();
  void writeBodyRecords();
  bool wants(const std::string& series) const;
  void removeStaleOutput();
  void writeWalls(const std::string& name);
  /// Broken bonds as lines between their spheres' current centres (vtk/bonds_*.vtp, bonds.pvd).
  void writeBrokenBonds();
  /// The series file `name` (e.g. "energy.csv"): new with its header, or cut back to the checkpoint's length.
  std::unique_ptr<AppendFile> openSeries(const std::string& name, const std::string& header,
                                         const OutputProgress* resumeFrom);

  const Simulation& sim_;
  std::filesystem::path dir_;
  std::unique_ptr<FolderLock> lock_;
  PvdSeries particlesPvd_, bodiesPvd_, wallsPvd_, bondsPvd_;
  std::vector<Vec3> wallVerts_;         ///< triangles of all walls, reference pose
  std::vector<std::int64_t> wallOf_;    ///< wall index of each triangle
  struct Series {
    CsvTable table;  ///< columns and row format only; rows go to `file`
    std::unique_ptr<AppendFile> file;
  };
  std::map<std::string, Series> series_;
  std::unique_ptr<AppendFile> particlesLong_;  ///< the single particles.csv, when that layout is chosen
  std::vector<std::pair<std::string, std::uint64_t>> resumeSeries_;  ///< for series opened after the start
  int frames_ = 0;
  std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace grist
