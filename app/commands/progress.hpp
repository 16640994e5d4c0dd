#pragma once
// Progress of a campaign (or a tuning) on stderr: a bar redrawn in place when stderr is a terminal (episodes
// done, rate, ETA), otherwise a plain line every few seconds (logs, batch jobs).
#include <chrono>
#include <string>

namespace mrm::app {

class Progress {
 public:
  // `total` episodes, of which `already` were finished before (resume): the rate counts new ones.
  // `who` starts the log lines, `unit` names what is counted.
  Progress(long total, long already, std::string who = "campaign", std::string unit = "episodes");
  void episode_done();       // not thread-safe: call under the caller's lock
  void set_done(long done);  // the same, for several at once
  void finish();             // the last line (ends the bar with a newline)
  double elapsed() const;    // s since construction

 private:
  void print(bool final_line);
  long total_, done_, already_;
  std::string who_, unit_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace mrm::app
