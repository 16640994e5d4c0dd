#pragma once
// Runs the shipped figure scripts (scripts/plot_figures.py, plot_campaign.py) with a Python that
// has what they import. Used by `mrm-ftc reproduce`, `mrm-ftc campaign` and mrm_ftc.reproduce.
#include <string>
#include <vector>

namespace mrm {

// Runs shipped_data_dir("scripts")/SCRIPT DIR [ARGS...] with a Python that can import `modules` (a Python
// import list; $MRM_PYTHON, /usr/bin/python3, python3 on PATH), its output silenced (it would
// name DIR, a staging directory). False, with a message on stderr starting with `who`, when there
// is no such Python, no script, or the script failed. SIGINT, SIGTERM or SIGHUP reaching the
// script is raised again in this process (the user stopped the command).
bool run_figure_script(const std::string& who, const std::string& script, const std::string& dir,
                       const std::vector<std::string>& args = {}, const std::string& modules = "matplotlib, numpy");

}  // namespace mrm
