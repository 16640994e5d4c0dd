#include "argument_check.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <vector>

#include "mrm/core/words.hpp"

namespace mrm::app {
namespace {

// An argument CLI11 would read as an option: "-x...", "--name[=value]", but not "-", "--" or a
// negative number (a value).
bool looks_like_option(const std::string& a) {
  if (a.size() < 2 || a[0] != '-' || a == "--") return false;
  char* end = nullptr;
  std::strtod(a.c_str(), &end);
  return !(end != nullptr && *end == '\0');
}

// The option name an argument uses: "--out" of "--out=DIR", "-h" of "-hV".
std::string typed_name(const std::string& a) {
  if (a.rfind("--", 0) == 0) return a.substr(0, a.find('='));
  return a.substr(0, 2);
}

// An option's names as typed: "--out", "-h".
std::vector<std::string> names_of(const CLI::Option& o) {
  std::vector<std::string> names;
  for (const auto& l : o.get_lnames()) names.push_back("--" + l);
  for (const auto& s : o.get_snames()) names.push_back("-" + s);
  return names;
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options())
    for (auto& n : names_of(*o)) names.push_back(std::move(n));
  return names;
}

const CLI::Option* find_option(const CLI::App& app, const std::string& typed) {
  for (const CLI::Option* o : app.get_options())
    for (const auto& n : names_of(*o))
      if (n == typed) return o;
  return nullptr;
}

std::string dashless(const std::string& s) { return s.substr(std::min(s.find_first_not_of('-'), s.size())); }

// The name to suggest for `typed`: one that starts it or that it starts (`--output` for `--out`,
// `--o` for `--out`), the longest such; else the closest by edit distance (mrm::suggestion).
std::string suggest(const std::string& typed, const std::vector<std::string>& names) {
  const std::string t = dashless(typed);
  std::string best;
  for (const auto& n : names) {
    const std::string d = dashless(n);
    if (d.size() < 2 || t.size() < 2) continue;
    if ((t.rfind(d, 0) == 0 || d.rfind(t, 0) == 0) && d.size() > dashless(best).size()) best = n;
  }
  if (!best.empty()) return best;
  std::vector<std::string> bare;
  bare.reserve(names.size());
  for (const auto& n : names) bare.push_back(dashless(n));
  const std::string s = suggestion(t, bare);
  if (s.empty()) return "";
  for (const auto& n : names)
    if (dashless(n) == s) return n;
  return "";
}

std::string did_you_mean(const std::string& s) { return s.empty() ? "" : fmt::format("; did you mean '{}'?", s); }

// The first unknown option among args[from..]: `app`'s options only (the values of those that
// take one are skipped), positionals and everything after `--` are not checked.
std::string check_options(const CLI::App& app, const std::string& who, const std::vector<std::string>& args,
                          std::size_t from) {
  for (std::size_t i = from; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") break;
    if (!looks_like_option(a)) continue;
    const std::string name = typed_name(a);
    const CLI::Option* o = find_option(app, name);
    if (!o)
      return fmt::format("{}: unknown option '{}'{} (see {} --help)", who, excerpt(name),
                         did_you_mean(suggest(name, option_names(app))), who);
    const bool attached = a.find('=') != std::string::npos || (a.rfind("--", 0) != 0 && a.size() > 2);
    if (o->get_items_expected_max() > 0 && o->get_type_size_max() > 0 && !attached) ++i;  // its value
  }
  return "";
}

}  // namespace

std::string unknown_argument(const CLI::App& root, int argc, const char* const* argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const std::string prog = root.get_name().empty() ? "mrm-ftc" : root.get_name();
  std::size_t i = 0;
  for (; i < args.size() && looks_like_option(args[i]); ++i) {
    const std::string name = typed_name(args[i]);
    if (!find_option(root, name))
      return fmt::format("{}: unknown option '{}'{} (see {} --help)", prog, excerpt(name),
                         did_you_mean(suggest(name, option_names(root))), prog);
  }
  if (i == args.size() || args[i] == "--") return "";
  const auto subs = root.get_subcommands([](const CLI::App*) { return true; });
  for (const CLI::App* sub : subs)
    if (sub->check_name(args[i])) return check_options(*sub, prog + " " + sub->get_name(), args, i + 1);
  // Not a command: suggest one, or a root option written without its dashes (`mrm-ftc version`).
  std::vector<std::string> names;
  names.reserve(subs.size());
  for (const CLI::App* sub : subs) names.push_back(sub->get_name());
  std::string s = suggestion(args[i], names);
  if (s.empty())
    for (const CLI::Option* o : root.get_options())
      for (const auto& l : o->get_lnames())
        if (l == args[i]) s = "--" + l;
  return fmt::format("{}: unknown command '{}'{} (commands: {}; see {} --help)", prog, excerpt(args[i]),
                     did_you_mean(s), fmt::join(names, ", "), prog);
}

}  // namespace mrm::app
