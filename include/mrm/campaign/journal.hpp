#pragma once
// The journal of a campaign's finished rows, for --resume after an interruption (even kill -9):
// one line per (episode, controller), appended and flushed as each episode finishes, each line
// with its own checksum (a line cut short by a kill is ignored). The first line names the
// campaign's fingerprint (CampaignSpec::fingerprint): a journal of other bytes is refused.
#include <cstdio>
#include <string>
#include <vector>

#include "mrm/campaign/campaign.hpp"

namespace mrm {

class CampaignJournal {
 public:
  // Starts a new journal at `path` (replacing any), for this spec and joint count.
  CampaignJournal(const std::string& path, const CampaignSpec& spec, int dof);
  // Reopens an existing journal for appending (after read_journal accepted it).
  CampaignJournal(const std::string& path);
  ~CampaignJournal();
  CampaignJournal(const CampaignJournal&) = delete;
  CampaignJournal& operator=(const CampaignJournal&) = delete;
  // Appends the rows of one finished episode and flushes them to the operating system.
  void append(const std::vector<EpisodeRow>& rows);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

// The rows of the episodes whose every controller's row is in the journal at `path`, checksums
// intact. Throws InputError (at the campaign file) if the journal was written for another
// fingerprint, joint count or controller list; a missing journal throws too (nothing to resume).
std::vector<EpisodeRow> read_journal(const std::string& path, const CampaignSpec& spec, int dof);

}  // namespace mrm
