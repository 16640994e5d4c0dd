#pragma once
// The journal of a campaign's finished rows, for --resume after an interruption (even kill -9):
// one line per (episode, controller), appended and flushed as each episode finishes, each line
// with its own checksum (a line cut short by a kill is ignored). The first line names the
// campaign's fingerprint (CampaignSpec::fingerprint), the next ones the program (version and
// revision) and the SHA-256 of every file the run read (the campaign file, the base scenario,
// robot files, the URDFs they name; a shipped model by its bytes): a journal written by another
// program or from other bytes is refused, naming what changed. Opened without following links
// (mrm/core/no_follow.hpp).
#include <cstdio>
#include <string>
#include <vector>

#include "mrm/campaign/campaign.hpp"

namespace mrm {

class CampaignJournal {
 public:
  // Starts a new journal at `path` (replacing any), for this spec and joint count.
  CampaignJournal(const std::string& path, const CampaignSpec& spec, int dof, const std::vector<SourceDigest>& files);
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
// intact. Throws InputError (at the campaign file) if the journal was written by another program,
// from files of other bytes than `files` (naming the first that differs), or for another
// fingerprint, joint count or controller list; a missing journal throws too (nothing to resume).
std::vector<EpisodeRow> read_journal(const std::string& path, const CampaignSpec& spec, int dof,
                                     const std::vector<SourceDigest>& files);

}  // namespace mrm
