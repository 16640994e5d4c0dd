// Journal lines (text, so that a person can read them):
//   mrm-campaign-journal 4 <fingerprint hex> <dof> <controllers, comma-separated> *<checksum hex>
//   program <version> <revision> *<checksum hex>
//   file <sha256 hex> <path> *<checksum hex>          (one per file the run read)
//   <episode> <controller index> <metric> <metric> ... <divergence cause> *<checksum hex>
// The metrics packed as pack_metrics() packs them (metric_columns order, then the cause's
// number), each in shortest round-trip text (read back bitwise). The checksum is FNV-1a 64 of
// the line before " *". Version 2 added the cause; version 3 the program and the SHA-256 of
// every file the run read (the URDF a robot file names, a shipped model's bytes); version 4 the
// benchmark's measures (peak error after onset, recovery time, control effort): a journal of an
// older version is refused on resume.
#include "mrm/campaign/journal.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "mrm/core/build_info.hpp"
#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/no_follow.hpp"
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

constexpr const char* kMagic = "mrm-campaign-journal ";
constexpr int kFormat = 4;

std::string header(const CampaignSpec& spec, int dof) {
  return fmt::format("{}{} {:016x} {} {}", kMagic, kFormat, spec.fingerprint, dof,
                     fmt::join(spec.controller_names(), ","));
}

std::string program_line() {
  const BuildInfo& b = build_info();
  return fmt::format("program {} {}", b.version, b.revision);
}

std::string file_line(const SourceDigest& f) { return "file " + f.sha256 + " " + f.path; }

// "mrm-ftc 0.4.0 (revision abc)" from a program line's body.
std::string program_text(const std::string& body) {
  std::istringstream in(body.substr(std::string("program ").size()));
  std::string version, revision;
  in >> version >> revision;
  return "mrm-ftc " + version + " (revision " + revision + ")";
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

CampaignJournal::CampaignJournal(const std::string& path, const CampaignSpec& spec, int dof,
                                 const std::vector<SourceDigest>& files)
    : path_(path) {
  // Not through a planted link (mrm/core/no_follow.hpp): "cannot write the campaign journal ...".
  file_ = core::fopen_for_writing(path, core::WriteMode::truncate, "the campaign journal " + path);
  std::string h = with_checksum(header(spec, dof)) + with_checksum(program_line());
  for (const SourceDigest& f : files) h += with_checksum(file_line(f));
  if (std::fwrite(h.data(), 1, h.size(), file_) != h.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write the campaign journal " + path);
}

CampaignJournal::CampaignJournal(const std::string& path) : path_(path) {
  file_ = core::fopen_for_writing(path, core::WriteMode::append, "the campaign journal " + path);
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

std::vector<EpisodeRow> read_journal(const std::string& path, const CampaignSpec& spec, int dof,
                                     const std::vector<SourceDigest>& files) {
  std::string text;
  if (!core::read_file(path, text, "the campaign journal " + path))
    throw InputError(spec.file, 0, "", "a campaign to resume; found no journal at " + path + " (run without --resume)");
  std::istringstream in(text);
  const std::string start_over = ", so its rows cannot be reused: run without --resume to start over";
  std::string line, body;
  if (!std::getline(in, line) || !checked_body(line, body) || body.rfind(kMagic, 0) != 0)
    throw InputError(spec.file, 0, "", "a campaign journal at " + path + "; it is damaged" + start_over);
  if (body.rfind(std::string(kMagic) + std::to_string(kFormat) + " ", 0) != 0)
    throw InputError(spec.file, 0, "",
                     "a campaign journal of format " + std::to_string(kFormat) + " at " + path +
                         "; it was written by an older mrm-ftc" + start_over);
  const std::string first = body;
  // The program, then every file the interrupted run read: each must be the same now.
  if (!std::getline(in, line) || !checked_body(line, body) || body.rfind("program ", 0) != 0)
    throw InputError(spec.file, 0, "", "a campaign journal at " + path + "; it is damaged" + start_over);
  if (body != program_line())
    throw InputError(spec.file, 0, "",
                     "the same program as the interrupted run; its journal (" + path + ") was written by " +
                         program_text(body) + ", this is " + program_text(program_line()) + start_over);
  std::map<std::string, std::string> then;  // path -> sha256
  std::streampos rows_start = in.tellg();
  while (std::getline(in, line) && checked_body(line, body) && body.rfind("file ", 0) == 0) {
    const std::size_t space = body.find(' ', 5);
    if (space == std::string::npos) break;
    then[body.substr(space + 1)] = body.substr(5, space - 5);
    rows_start = in.tellg();
  }
  in.clear();
  in.seekg(rows_start);
  for (const SourceDigest& f : files) {
    const auto it = then.find(f.path);
    if (it == then.end())
      throw InputError(spec.file, 0, "",
                       "the same files as the interrupted run; " + f.path + " was not read by it (journal " + path +
                           ")" + start_over);
    if (it->second != f.sha256)
      throw InputError(spec.file, 0, "",
                       "the same files as the interrupted run; " + f.path + " changed since (SHA-256 " +
                           it->second.substr(0, 12) + "... then, " + f.sha256.substr(0, 12) + "... now; journal " +
                           path + ")" + start_over);
    then.erase(it);
  }
  if (!then.empty())
    throw InputError(spec.file, 0, "",
                     "the same files as the interrupted run; it read " + then.begin()->first +
                         ", which this one does not (journal " + path + ")" + start_over);
  if (first != header(spec, dof))
    throw InputError(spec.file, 0, "",
                     "the same campaign as the interrupted run (" + path +
                         "); the campaign file, its base scenario or its robot file changed since" + start_over);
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
