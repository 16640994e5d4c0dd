// Journal lines (text, so that a person can read them):
//   mrm-campaign-journal 2 <fingerprint hex> <dof> <controllers, comma-separated> *<checksum hex>
//   <episode> <controller index> <metric> <metric> ... <divergence cause> *<checksum hex>
// The metrics packed as pack_metrics() packs them (metric_columns order, then the cause's
// number), each in shortest round-trip text (read back bitwise). The checksum is FNV-1a 64 of
// the line before " *". Version 2 added the cause: a version-1 journal is refused on resume.
#include "mrm/campaign/journal.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/number_text.hpp"

namespace mrm {
namespace {

std::string with_checksum(const std::string& body) { return body + fmt::format(" *{:016x}\n", fnv1a64(body)); }

// The body of an intact line, or false.
bool checked_body(const std::string& line, std::string& body) {
  const std::size_t star = line.rfind(" *");
  if (star == std::string::npos || line.size() != star + 18) return false;
  body = line.substr(0, star);
  std::uint64_t sum = 0;
  const char* first = line.data() + star + 2;
  const auto res = std::from_chars(first, line.data() + line.size(), sum, 16);
  return res.ec == std::errc() && res.ptr == line.data() + line.size() && sum == fnv1a64(body);
}

std::string header(const CampaignSpec& spec, int dof) {
  return fmt::format("mrm-campaign-journal 2 {:016x} {} {}", spec.fingerprint, dof,
                     fmt::join(spec.controller_names(), ","));
}

bool parse_row(const std::string& body, int dof, std::size_t controllers, EpisodeRow& row) {
  std::istringstream in(body);
  std::string tok;
  if (!(in >> row.episode >> row.controller) || row.episode < 0 || row.controller >= controllers) return false;
  std::vector<double> packed;
  while (in >> tok) {
    double x = 0.0;
    const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), x);
    if (res.ec != std::errc() || res.ptr != tok.data() + tok.size()) return false;
    packed.push_back(x);
  }
  return packed.size() == packed_metric_size(dof) && unpack_metrics(packed.data(), dof, row.metrics);
}

}  // namespace

CampaignJournal::CampaignJournal(const std::string& path, const CampaignSpec& spec, int dof) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write the campaign journal " + path);
  const std::string h = with_checksum(header(spec, dof));
  std::fwrite(h.data(), 1, h.size(), file_);
  std::fflush(file_);
}

CampaignJournal::CampaignJournal(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot append to the campaign journal " + path);
}

CampaignJournal::~CampaignJournal() {
  if (file_) std::fclose(file_);
}

void CampaignJournal::append(const std::vector<EpisodeRow>& rows) {
  std::string text;
  for (const auto& r : rows) {
    std::string body = fmt::format("{} {}", r.episode, r.controller);
    std::vector<double> packed(packed_metric_size(r.metrics.dof()));
    pack_metrics(r.metrics, packed.data());
    for (double x : packed) body += " " + fmt_number(x);
    text += with_checksum(body);
  }
  // A kill between lines leaves whole lines; a kill inside one leaves a line that fails its check.
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot append to the campaign journal " + path_);
}

std::vector<EpisodeRow> read_journal(const std::string& path, const CampaignSpec& spec, int dof) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(spec.file, 0, "", "a campaign to resume; found no journal at " + path + " (run without --resume)");
  std::string line, body;
  const bool header_ok = std::getline(in, line) && checked_body(line, body) && body == header(spec, dof);
  if (!header_ok)
    throw InputError(spec.file, 0, "",
                     "the same campaign as the interrupted run (" + path +
                         "); the campaign file, its base scenario or its robot file changed since, so its rows "
                         "cannot be reused: run without --resume to start over");
  const std::size_t nc = spec.controllers.size();
  std::map<long, std::vector<EpisodeRow>> by_episode;
  while (std::getline(in, line)) {
    EpisodeRow row;
    if (in.eof()) break;  // the last line without its newline: cut short by the interruption
    if (!checked_body(line, body) || !parse_row(body, dof, nc, row) || row.episode >= spec.episode_count()) continue;
    auto& rows = by_episode[row.episode];
    bool seen = false;
    for (const auto& r : rows) seen = seen || r.controller == row.controller;
    if (!seen) rows.push_back(std::move(row));
  }
  std::vector<EpisodeRow> done;
  for (auto& [episode, rows] : by_episode)
    if (rows.size() == nc)
      for (auto& r : rows) done.push_back(std::move(r));
  return done;
}

}  // namespace mrm
