#pragma once
// A campaign file (docs/campaigns.md) as parsed and checked: the base scenario, the controllers,
// the grid and the drawn parameters. The campaign layer (mrm/campaign/campaign.hpp) runs it.
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/controller_spec.hpp"
#include "mrm/simulation/external_controller.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

// One `vary` or `grid` entry: a scenario key path and what it takes.
struct CampaignAxis {
  enum class Kind { uniform, log_uniform, normal, choice, grid };
  std::string path;  // e.g. "faults[0].at", "robot.modules[2].link.mass"
  Kind kind = Kind::grid;
  double a = 0.0, b = 0.0;          // uniform/log_uniform: [a, b]; normal: mean a, standard deviation b
  double lo = 0.0, hi = 0.0;        // normal only: truncation bounds (-inf, +inf when not truncated)
  std::vector<std::string> values;  // choice / grid: each value as YAML text
  SourceLocation where;             // the campaign file, the entry's line, the path
};

// One `controllers` entry: a plain type (its default gains; the base's controller gains and
// options and any controller.* path of grid/vary apply), or a controller block (type, preset,
// gains, options) that replaces the base's `controller:` (a campaign with a block entry has no
// grid/vary path under controller.).
struct CampaignController {
  std::string name;     // the rows' `controller` column; unique in the campaign; default the type
  ControllerSpec spec;  // a plain type: spec.type only
  bool block = false;   // spec is a whole controller block
  SourceLocation where;
};

// The most episodes a campaign runs in all (grid points x `episodes`), and so the most of each:
// a fixed number, the same on every machine, that one machine can run (docs/campaigns.md).
inline constexpr long kMaxCampaignEpisodes = 1000000;

struct CampaignSpec {
  std::string file;                             // the campaign file
  std::string base;                             // the base scenario file (resolved against the campaign file)
  std::vector<CampaignController> controllers;  // in the file's order
  SourceLocation controllers_where;
  long episodes_per_point = 1;  // `episodes`: draws per grid point
  std::uint64_t seed = 0;
  std::vector<CampaignAxis> grid;  // file order; the last one varies fastest
  std::vector<CampaignAxis> vary;  // file order
  // A hash of the bytes of the campaign file, the base scenario and its robot file: a journal
  // written for other bytes is refused on resume.
  std::uint64_t fingerprint = 0;
  // The files read: the campaign file, then the base scenario's (Scenario::sources). Empty in a
  // spec made in code.
  std::vector<SourceDigest> sources;
  // The base scenario, read and parsed once: every episode is loaded from it (episode_scenario).
  // Null in a spec made in code: each episode then reads the base file.
  std::shared_ptr<const ScenarioSource> base_source;
  // Not a file key: the command line's `campaign --isolate` (docs/benchmark.md). When set, the runs
  // of `type: plugin` controllers each run in a child process (fork), so that a plugin that
  // crashes ends its own row (diverged, cause controller_crashed) and not the campaign.
  bool isolate_plugins = false;

  long grid_points() const;
  long episode_count() const { return grid_points() * episodes_per_point; }
  // The grid paths then the vary paths: the parameter columns of episodes.csv.
  std::vector<std::string> parameter_columns() const;
  std::vector<std::string> controller_names() const;
};

// The product of the grid lists' lengths as exact decimal text ("1" for no grid), whatever its size.
std::string grid_point_count(const std::vector<CampaignAxis>& grid);

// Parses and checks a campaign file (strict: unknown keys, types, ranges; InputError
// FILE:LINE: KEY: EXPECTED). Does not load the scenario (see validate_campaign).
CampaignSpec load_campaign_file(const std::string& path);

// mrm_ftc.campaign(..., controllers={name: Class}) (docs/python.md): each `type: python` entry of
// the file takes the class of its name (its gains from the entry); every other class is appended
// after the file's entries, in the given order, as a block with its default gains, its rows named
// by its name. InputError (at `where`, or at the entry) for a name that an entry of another type
// has, a python entry without a class of its name, and a grid/vary controller.* path (the
// appended blocks are whole controllers). The class's file joins the sources and the journal's
// fingerprint. Without classes, does nothing (a python entry then fails when it is built).
void bind_external_controllers(CampaignSpec& spec, const ExternalControllers& external, const SourceLocation& where);

// Episode e's parameter values as YAML/CSV text, in parameter_columns() order. Pure function of
// (spec, e).
std::vector<std::string> episode_values(const CampaignSpec& spec, long episode);

// The episode's scenario for the spec's controller number `controller`, loaded and checked
// (throws InputError at the campaign file's line and path on a draw the scenario cannot take).
Scenario episode_scenario(const CampaignSpec& spec, long episode, std::size_t controller);

// Loads every episode's scenario with every controller and builds its simulator (then drops
// it), on `workers` threads; throws the InputError of the lowest failing episode. Nothing runs.
// Returns the robot's joint count (the same in every episode, or an InputError). Keeps nothing
// per episode; `progress` (if set) is called, one call at a time, with the episodes checked so
// far and the total (the CLI's progress line of a long pre-check).
using CheckProgress = std::function<void(long checked, long total)>;
int validate_campaign(const CampaignSpec& spec, int workers, const CheckProgress& progress = {});

// validate_campaign's check of a share of the episodes (MPI ranks split the pass): episode 0
// (whose joint count every other must have) and the episodes e > 0 with e % stride == offset
// (stride >= 1, 0 <= offset < stride; stride 1: all of them). A bad episode does not throw:
// first_bad is the lowest bad episode of the share (episode_count() when none) and error its
// InputError; an error of any other kind is thrown. validate_campaign(spec, w, p) is
// check_campaign_share(spec, w, 1, 0, p) with the error rethrown.
struct CampaignShareCheck {
  int dof = 0;  // episode 0's joint count (0 when episode 0 is bad)
  long first_bad = 0;
  std::exception_ptr error;  // set when first_bad < episode_count()
};
CampaignShareCheck check_campaign_share(const CampaignSpec& spec, int workers, long stride, long offset,
                                        const CheckProgress& progress = {});

}  // namespace mrm
