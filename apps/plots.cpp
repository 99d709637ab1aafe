#include "plots.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>

namespace dpem::cli {

namespace {

// A single-quoted shell word.
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

int Run(const std::string& command) {
  const int status = std::system(command.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The command's standard output, without the trailing newline; "" when it fails.
std::string Output(const std::string& command) {
  std::string out;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
      out.append(buffer, n);
    if (::pclose(pipe) != 0) return "";
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

bool CanImportMatplotlib(const std::string& python) {
  return Run(Quote(python) + " -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

}  // namespace

std::string FindPlotPython() {
  if (const char* forced = std::getenv("DPEM_PYTHON")) {
    return CanImportMatplotlib(forced) ? forced : "";
  }
  for (const char* candidate : {"/usr/bin/python3", "python3"}) {
    if (CanImportMatplotlib(candidate)) return candidate;
  }
  return "";
}

std::filesystem::path PlotScript(const std::string& python) {
  if (const char* forced = std::getenv("DPEM_PLOT_SCRIPT")) return forced;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside =
        exe.parent_path().parent_path() / DPEM_PLOT_MODULE_BESIDE_BINARY;
    if (std::filesystem::is_regular_file(beside, ec)) return beside;
  }
  if (python.empty()) return {};
  // find_spec of a top-level package reads no code of it: dpem/__init__.py (and with it the
  // compiled extension) is not imported.
  const std::string where =
      Output(Quote(python) +
             " -c 'import importlib.util as u, os; s = u.find_spec(\"dpem\"); "
             "print(os.path.join(list(s.submodule_search_locations)[0], \"compare_plots.py\") "
             "if s and s.submodule_search_locations else \"\")' 2>/dev/null");
  if (!where.empty() && std::filesystem::is_regular_file(where, ec)) return where;
  return {};
}

std::string RunPlotScript(const std::filesystem::path& dir) {
  const std::string python = FindPlotPython();
  if (python.empty()) {
    return "plots skipped: no Python with matplotlib found (install python3-matplotlib, or set "
           "DPEM_PYTHON)";
  }
  const std::filesystem::path script = PlotScript(python);
  if (script.empty() || !std::filesystem::exists(script)) {
    return "plots skipped: the plot module dpem/compare_plots.py was found neither beside the "
           "binary (../" DPEM_PLOT_MODULE_BESIDE_BINARY
           ") nor on the Python path (set "
           "DPEM_PLOT_SCRIPT to it)";
  }
  const std::string command =
      Quote(python) + " " + Quote(script.string()) + " " + Quote(dir.string()) + " >/dev/null";
  const int code = Run(command);
  if (code != 0) {
    return "plots failed: " + script.filename().string() + " exited with " + std::to_string(code);
  }
  return "wrote the plots soc.png/.svg and engine_points.png/.svg to " + dir.string();
}

}  // namespace dpem::cli
