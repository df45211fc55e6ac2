// grist plot: PNG figures of a run's output folder, drawn by the grist_plot
// Python package (python/grist_plot, docs/output.md "Plots").
#pragma once

#include <string>

namespace grist {

/// Runs `python3 -m grist_plot folder` with PYTHONPATH pointing at the
/// package and returns its exit code (0 written, 2 bad input); 2 as well,
/// with a message, when the interpreter cannot be started.
int runPlotCommand(const std::string& folder);

/// After a finished `grist run` with output.plots: true. A failure is a
/// warning naming the folder and the command to retry; the run's results
/// are written either way, so it never changes the run's exit code.
void plotAfterRun(const std::string& folder);

/// The folder that holds grist_plot/: the installed copy beside the binary
/// (<prefix>/share/grist/python) when there is one, else the source tree's.
std::string plotPackagePath();

}  // namespace grist
