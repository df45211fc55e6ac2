// ParaView collection (.pvd) index: lists each output frame with its
// simulation time, so ParaView's time slider shows real time instead of the
// frame number. Rewritten whole after every frame (with writeFileAtomic), so
// a killed run still leaves a valid index of the frames written so far.
#pragma once
#include <string>
#include <vector>

namespace grist {

class PvdSeries {
 public:
  /// Appends one frame. `relativeFile` is relative to the .pvd file's
  /// directory (ParaView resolves it that way). Throws grist::Error if
  /// `time` is not finite (ParaView cannot parse "nan"/"inf" timesteps).
  void add(double time, const std::string& relativeFile);

  /// The whole .pvd document.
  std::string str() const;

  std::size_t size() const { return entries_.size(); }
  double time(std::size_t k) const { return entries_[k].time; }
  const std::string& file(std::size_t k) const { return entries_[k].file; }

 private:
  struct Entry {
    double time;
    std::string file;
  };
  std::vector<Entry> entries_;
};

}  // namespace grist
