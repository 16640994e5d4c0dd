#pragma once
// Private to the loaders: a YAML document as an immutable tree, built once from yaml-cpp's parser
// events (one pass over the text; yaml-cpp's own node tree is never built).
//
// Why not yaml-cpp's nodes: a parsed file is read by many loads (a campaign loads its base
// scenario once per episode and controller, on several threads). yaml-cpp's nodes cannot be
// shared between threads once one of them is edited (assignment merges their memory), and their
// copies (YAML::Clone) lose the line numbers that every message names. These nodes are const once
// built: any number of threads read one tree, and a key-path override (key_paths.hpp) builds new
// nodes only along its path, sharing everything else with the parsed file.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace YAML {
class Emitter;
}

namespace mrm::io {

struct DocNode;
using DocPtr = std::shared_ptr<const DocNode>;

struct DocNode {
  enum class Kind : unsigned char { null, scalar, list, map };
  struct Entry {
    DocPtr key;  // a scalar for every key the loaders accept (they reject the others)
    DocPtr value;
  };

  Kind kind = Kind::null;
  int line = 0;                // 1-based line of the node's first character; 0 when unknown (made by an override)
  std::string tag;             // yaml-cpp's: "?" plain, "!" quoted (non-plain), or an explicit tag
  unsigned char style = 0;     // a list's or map's style as written: YAML::EmitterStyle (default, block, flow)
  std::string text;            // a scalar's text, as written (unquoted)
  bool has_number = false;     // a scalar that an override put as a number: `number` is it, `text` its
  double number = 0.0;         // shortest round-trip text (so both read the same value)
  std::vector<DocPtr> items;   // a list's elements
  std::vector<Entry> entries;  // a map's entries, in file order (duplicate keys kept: the Map reader refuses them)

  bool is_scalar() const noexcept { return kind == Kind::scalar; }
  bool is_null() const noexcept { return kind == Kind::null; }
  bool is_list() const noexcept { return kind == Kind::list; }
  bool is_map() const noexcept { return kind == Kind::map; }
  // A scalar written in quotes, or tagged !!str: a string, never a number or a word.
  bool quoted() const noexcept { return tag == "!" || tag == "tag:yaml.org,2002:str"; }
  std::size_t size() const noexcept {
    return kind == Kind::list ? items.size() : kind == Kind::map ? entries.size() : 0;
  }
};

// The documents of a YAML stream, each a tree. Throws mrm::InputError at `file` (with the line)
// for text that is not YAML, an alias to a node that contains it, or a token that cannot start
// a node (yaml-cpp 0.7 would report such a token as an endless run of null documents).
struct ParsedStream {
  std::vector<DocPtr> documents;
};
ParsedStream parse_yaml_stream(const std::string& text, const std::string& file);

// A fresh node.
DocPtr make_scalar(std::string text, std::string tag = "?", int line = 0);
DocPtr make_number(double value, std::string text);
DocPtr make_null(int line = 0);

// Writes the node as yaml-cpp writes the node it would have parsed (the same tags and styles):
// the campaign's choice and grid values become text in episodes.csv this way.
void emit(YAML::Emitter& out, const DocNode& node);

}  // namespace mrm::io
