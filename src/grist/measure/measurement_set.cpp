#include "grist/measure/measurement_set.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "grist/io/binary_stream.hpp"
#include "grist/sim/output_writer.hpp"
#include "grist/sim/simulation.hpp"

namespace grist {

namespace {

class NoFiles final : public MeasureFiles {
 public:
  void appendRow(const std::string&, const std::vector<std::string>&, const std::vector<double>&) override {}
  void writeFile(const std::string&, const std::string&) override {}
  bool enabled() const override { return false; }
};

class FolderFiles final : public MeasureFiles {
 public:
  explicit FolderFiles(OutputWriter& out) : out_(out) {}
  void appendRow(const std::string& name, const std::vector<std::string>& columns,
                 const std::vector<double>& row) override {
    out_.appendMeasurementRow(name, columns, row);
  }
  void writeFile(const std::string& name, const std::string& content) override {
    out_.writeMeasurementFile(name, content);
  }
  bool enabled() const override { return true; }

 private:
  OutputWriter& out_;
};

/// The plain numbers of a result, "value" first: a snapshot series' columns.
std::vector<std::string> scalarFields(const nlohmann::json& r) {
  std::vector<std::string> c = {"value"};
  for (const auto& [k, v] : r.items())
    if (k != "value" && k != "time" && v.is_number()) c.push_back(k);
  return c;
}

}  // namespace

MeasurementSet::MeasurementSet(const Simulation& sim) : sim_(sim), files_(std::make_unique<NoFiles>()) {
  for (const auto& spec : sim.scenario().measures) entries_.push_back(Entry{makeMeasurement(spec, sim), {}, 0, {}, false});
}

MeasurementSet::~MeasurementSet() = default;

void MeasurementSet::attach(OutputWriter* out) {
  if (out) files_ = std::make_unique<FolderFiles>(*out);
  else files_ = std::make_unique<NoFiles>();
}

void MeasurementSet::begin() {
  for (auto& e : entries_) {
    e.m->begin(sim_);
    sampleSeries(e);
  }
}

void MeasurementSet::stageBegun(const std::string& stage) {
  for (auto& e : entries_) e.m->stageBegun(sim_, stage);
}

void MeasurementSet::stageEnded(const std::string& stage) {
  for (auto& e : entries_)
    if (e.m->spec().at == stage && e.taken.is_null()) e.taken = take(e);
}

void MeasurementSet::afterStep() {
  for (auto& e : entries_) {
    if (!e.taken.is_null()) continue;  // taken at its stage's end: nothing more to follow
    e.m->afterStep(sim_, *files_);
    sampleSeries(e);
  }
}

void MeasurementSet::sampleSeries(Entry& e) {
  const MeasureSpec& s = e.m->spec();
  if (s.interval <= 0 || e.m->recorder()) return;
  // Every interval, as the output frames (half a step of slack).
  const double t = sim_.time() + 0.5 * sim_.dt();
  if (t < static_cast<double>(e.nextSample) * s.interval) return;
  while (static_cast<double>(e.nextSample) * s.interval <= t) ++e.nextSample;
  const nlohmann::json r = e.m->evaluate(sim_, *files_);
  if (e.columns.empty()) e.columns = scalarFields(r);
  std::vector<std::string> cols = {"time"};
  cols.insert(cols.end(), e.columns.begin(), e.columns.end());
  std::vector<double> row = {sim_.time()};
  for (const auto& c : e.columns)
    row.push_back(r.contains(c) && r[c].is_number() ? r[c].get<double>()
                                                    : std::numeric_limits<double>::quiet_NaN());
  files_->appendRow(s.name, cols, row);
}

nlohmann::json MeasurementSet::take(Entry& e) {
  nlohmann::json r = e.m->evaluate(sim_, *files_);
  nlohmann::json out = {{"type", e.m->spec().type}};
  for (const auto& [k, v] : r.items()) out[k] = v;
  out["at"] = e.m->spec().at.empty() ? "end" : e.m->spec().at;
  out["time"] = sim_.time();
  if (const auto& ref = e.m->spec().reference)
    out["reference"] = {{"value", ref->value}, {"uncertainty", ref->uncertainty}};
  if (e.m->spec().interval > 0 && !out.contains("series")) out["series"] = "measurements/" + e.m->spec().name + ".csv";
  if (e.resumedFresh)
    out["note"] = "added to the scenario after the checkpoint this run resumed from: it followed the run from there";
  return out;
}

nlohmann::json MeasurementSet::results() {
  nlohmann::json out = nlohmann::json::object();
  for (auto& e : entries_) out[e.m->spec().name] = e.taken.is_null() ? take(e) : e.taken;
  return out;
}

void MeasurementSet::save(BinaryWriter& w) const {
  w.pod<std::uint64_t>(entries_.size());
  for (const auto& e : entries_) {
    w.str(e.m->spec().name);
    w.str(e.m->spec().type);
    // JSON numbers are written in shortest round-trip form: bit-identical on restore.
    const nlohmann::json j = {{"taken", e.taken}, {"next_sample", e.nextSample}, {"columns", e.columns},
                              {"state", e.m->state()}};
    w.str(j.dump());
  }
}

void MeasurementSet::load(BinaryReader& r) {
  const auto n = r.pod<std::uint64_t>();
  if (n > r.remaining() / 24) r.fail("a measurement list longer than the file");
  for (auto& e : entries_) e.resumedFresh = true;
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::string name = r.str(), type = r.str(), text = r.str();
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) r.fail(fmt::format("measurement '{}' with a garbled state", name));
    for (auto& e : entries_) {
      if (e.m->spec().name != name || e.m->spec().type != type) continue;
      try {
        e.taken = j.at("taken");
        e.nextSample = j.at("next_sample").get<long long>();
        e.columns = j.at("columns").get<std::vector<std::string>>();
        e.m->restore(j.at("state"));
      } catch (const nlohmann::json::exception& ex) {
        r.fail(fmt::format("measurement '{}' with a state grist did not write ({})", name, ex.what()));
      }
      e.resumedFresh = false;
    }
  }
}

}  // namespace grist
