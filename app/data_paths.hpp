#pragma once
// Where the command-line tool finds its data (scenarios, scripts) and a Python for its scripts.
#include <string>
#include <vector>

namespace mrm::app {

// $env_name if set; else the source tree's directory when built in place; else the installed one.
std::string data_dir(const char* env_name, const char* in_source, const char* installed);

// The directory of the shipped scripts (plot_figures.py, plot_campaign.py).
std::string scripts_dir();

// Runs scripts_dir()/SCRIPT DIR [ARGS...] with a Python that can import `modules` (a Python
// import list; $MRM_PYTHON, /usr/bin/python3, python3 on PATH), its output silenced (it would
// name DIR, a staging directory). False, with a message on stderr starting with `who`, when there
// is no such Python, no script, or the script failed.
bool run_figure_script(const std::string& who, const std::string& script, const std::string& dir,
                       const std::vector<std::string>& args = {}, const std::string& modules = "matplotlib, numpy");

}  // namespace mrm::app
