#pragma once
// Where the data shipped with mrm-ftc is found: models/ (robot files such as mrm3.yaml),
// scenarios/ (scenario and study files, e.g. paper_study.yaml) and scripts/ (the figure scripts).
//
// No path of the source tree is compiled into anything that is installed. The build tree has the
// installed layout in miniature: CMake links BUILD/share/mrm/{models,scenarios,scripts} to the
// source directories, so a program finds its data the same way in both places (docs/install.md).
#include <string>

namespace mrm {

// The directory of one kind of shipped data ("models", "scenarios" or "scripts"), the first of:
//  1. $MRM_MODELS_DIR, $MRM_SCENARIOS_DIR or $MRM_SCRIPTS_DIR (the kind's own variable), if set;
//  2. $MRM_DATA_DIR/KIND, if MRM_DATA_DIR is set;
//  3. ANCESTOR/share/mrm/KIND for the nearest ancestor (at most 4 levels up) of the directory of
//     the program or shared object that holds this library, where that directory exists: the
//     build tree (BUILD/mrm-ftc, BUILD/tests/..., BUILD/python/mrm_ftc.so) and an installed copy
//     under any prefix (PREFIX/bin/mrm-ftc, PREFIX/lib/python3/dist-packages/mrm_ftc.so);
//  4. the install directory configured at build time (CMAKE_INSTALL_FULL_DATADIR/mrm/KIND),
//     for programs of one's own linked with an installed libmrm.
// The result may not exist (callers say what they looked for, and where).
std::string shipped_data_dir(const std::string& kind);

}  // namespace mrm
