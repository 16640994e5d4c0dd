#pragma once
// `mrm-ftc campaign FILE --out DIR [--workers N] [--resume] [--no-figures]` (docs/campaigns.md).
#include <string>

namespace mrm::app {

struct CampaignCommand {
  std::string file, out_dir;
  int workers = 0;  // 0: hardware threads (1 per rank under mpirun)
  bool resume = false;
  bool no_figures = false;
};

// Exit code: 0 done (diverged episodes are results), 1 the figures could not be made (the
// tables are written). Bad input throws InputError before anything is written.
int run_campaign_command(const CampaignCommand& cmd);

}  // namespace mrm::app
