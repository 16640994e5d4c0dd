#pragma once
// `mrm-ftc tune FILE --out DIR [--workers N] [--no-figures]` (docs/tuning.md).
#include <string>

namespace mrm::app {

struct TuneCommand {
  std::string file, out_dir;
  int workers = 0;  // 0: the hardware threads
  bool no_figures = false;
};

// Exit code: 0 done, 1 the figures could not be made (the tables are written). Bad input throws
// InputError before anything runs or is written.
int run_tune_command(const TuneCommand& cmd);

}  // namespace mrm::app
