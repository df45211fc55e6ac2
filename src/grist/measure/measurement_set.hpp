// The measurements of a run and when each is taken: at the end of the run,
// at the end of its `at` stage (kept until results.json is written), and,
// with an interval, as a time series. Owned by the Simulation; its state
// (results taken, series columns and counters, each recorder's record) is
// part of the checkpoint.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grist/measure/measurement.hpp"

namespace grist {

class Simulation;
class OutputWriter;
class BinaryWriter;
class BinaryReader;

class MeasurementSet {
 public:
  explicit MeasurementSet(const Simulation& sim);
  ~MeasurementSet();
  /// Where files go (null: nowhere, e.g. a run without an output folder).
  void attach(OutputWriter* out);
  /// A fresh run starts (not called on a resume).
  void begin();
  void stageBegun(const std::string& stage);
  void stageEnded(const std::string& stage);
  void afterStep();
  /// results.json's "measurements": each taken result, or evaluated now.
  nlohmann::json results();
  std::size_t size() const { return entries_.size(); }

  void save(BinaryWriter& w) const;
  /// Restore what the checkpoint holds for measurements of the same name and
  /// type; a measurement added since starts fresh (noted in its result).
  void load(BinaryReader& r);

 private:
  struct Entry {
    std::unique_ptr<Measurement> m;
    nlohmann::json taken;                 ///< the result at the end of its stage, once taken
    long long nextSample = 0;             ///< snapshot series: the next interval index
    std::vector<std::string> columns;     ///< snapshot series: fixed by the first row
    bool resumedFresh = false;            ///< added to the scenario after the checkpoint
  };
  nlohmann::json take(Entry& e);
  void sampleSeries(Entry& e);

  const Simulation& sim_;
  std::vector<Entry> entries_;
  std::unique_ptr<MeasureFiles> files_;
};

}  // namespace grist
