#include "grist/io/pvd_writer.hpp"

#include <cmath>

#include <fmt/format.h>

#include "grist/core/error.hpp"

namespace grist {

namespace {

// File names come from the user's output prefix, which may hold any text.
std::string xmlEscape(const std::string& s) {
  std::string r;
  for (const char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

}  // namespace

void PvdSeries::add(double time, const std::string& relativeFile) {
  if (!std::isfinite(time)) throw Error(fmt::format("PVD entry '{}': time {} is not finite", relativeFile, time));
  entries_.push_back({time, relativeFile});
}

std::string PvdSeries::str() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  // fmt "{}" is the shortest text that parses back to the same double, so
  // frame times are exact and close frames never collapse onto one time.
  for (const Entry& e : entries_)
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time,
                       xmlEscape(e.file));
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace grist
