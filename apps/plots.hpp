// Running the plot module of the Python package (dpem/compare_plots.py, the one that
// dpem.plot.compare_folder uses too) on a comparison's files: it needs a Python with matplotlib,
// which the command line looks for and, when there is none, skips with a message.
#pragma once

#include <filesystem>
#include <string>

namespace dpem::cli {

// The first interpreter that can import matplotlib: $DPEM_PYTHON when set (and only it), else
// /usr/bin/python3 (Debian's, with python3-matplotlib), else python3 on the PATH; "" when none.
std::string FindPlotPython();

// The plot module's file, the first of: $DPEM_PLOT_SCRIPT when set; beside the binary,
// BIN/../share/dpem/compare_plots.py (the installed copy, PREFIX/bin/dpem, or the build tree's,
// BUILD/apps/dpem); the dpem package that `python` finds on its path (located without importing
// it, so its compiled extension need not load). Empty when none is found.
std::filesystem::path PlotScript(const std::string& python);

// Runs the module as a script on `dir`. Returns a line for the user: what was written, or why the
// plots were skipped or failed (never an error: the results are written either way).
std::string RunPlotScript(const std::filesystem::path& dir);

}  // namespace dpem::cli
