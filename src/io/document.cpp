#include "document.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "mrm/core/input_error.hpp"

namespace mrm::io {
namespace {

int line_of(const YAML::Mark& m) { return m.is_null() ? 0 : m.line + 1; }

// Builds each document's tree from the parser's events, as yaml-cpp's NodeBuilder builds its
// nodes (the same kinds, tags, styles and marks), with two differences: an alias is the node it
// names (shared, never copied: a "billion laughs" file stays as small as its text), and an alias
// to a list or map that contains it is refused (yaml-cpp would build a cycle).
class TreeBuilder final : public YAML::EventHandler {
 public:
  explicit TreeBuilder(const std::string& file) : file_(file) {}

  std::vector<DocPtr> documents;

  void OnDocumentStart(const YAML::Mark&) override {
    node_seen_ = false;
    stack_.clear();
    anchors_.clear();
    open_anchors_.clear();
    root_.reset();
  }
  void OnDocumentEnd() override { documents.push_back(root_ ? root_ : make_null()); }

  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override {
    // yaml-cpp 0.7 never consumes a token that cannot start a node (e.g. a file that is just
    // ","): it reports a null document at that token again and again (yaml-cpp issue #1040). A
    // null document at the same place as the one before is that token.
    if (!node_seen_ && last_null_root_ && last_null_root_->pos == m.pos)
      throw InputError(file_, m.line + 1, "", "valid YAML (a node; got a token that cannot start one)");
    if (!node_seen_) last_null_root_ = m;
    node_seen_ = true;
    add(make_null(line_of(m)), anchor);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    node_seen_ = true;
    if (open_anchors_.count(anchor))
      throw InputError(file_, line_of(m), "", "valid YAML without an alias to a node that contains it");
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) throw InputError(file_, line_of(m), "", "valid YAML (an alias to an unknown anchor)");
    add(it->second, 0);
  }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor, const std::string& value) override {
    node_seen_ = true;
    add(make_scalar(value, tag, line_of(m)), anchor);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value style) override {
    open(DocNode::Kind::list, m, tag, anchor, style);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value style) override {
    open(DocNode::Kind::map, m, tag, anchor, style);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    std::shared_ptr<DocNode> node;
    YAML::anchor_t anchor = 0;
    DocPtr key;  // a map's key waiting for its value
  };

  void open(DocNode::Kind kind, const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
            YAML::EmitterStyle::value style) {
    node_seen_ = true;
    auto n = std::make_shared<DocNode>();
    n->kind = kind;
    n->line = line_of(m);
    n->tag = tag;
    n->style = static_cast<unsigned char>(style);
    if (anchor) open_anchors_.insert(anchor);
    stack_.push_back(Frame{std::move(n), anchor, nullptr});
  }
  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.anchor) open_anchors_.erase(f.anchor);
    add(std::move(f.node), f.anchor);
  }
  void add(DocPtr n, YAML::anchor_t anchor) {
    if (anchor) anchors_[anchor] = n;
    if (stack_.empty()) {
      root_ = std::move(n);
      return;
    }
    Frame& f = stack_.back();
    if (f.node->kind == DocNode::Kind::list) {
      f.node->items.push_back(std::move(n));
    } else if (!f.key) {
      f.key = std::move(n);
    } else {
      f.node->entries.push_back(DocNode::Entry{std::move(f.key), std::move(n)});
      f.key = nullptr;
    }
  }

  const std::string& file_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, DocPtr> anchors_;
  std::set<YAML::anchor_t> open_anchors_;
  DocPtr root_;
  bool node_seen_ = false;                    // the current document's root has been reported
  std::optional<YAML::Mark> last_null_root_;  // where the last null document's root was
};

YAML::Node to_yaml(const DocNode& n) {
  YAML::Node y;
  switch (n.kind) {
    case DocNode::Kind::null:
      y = YAML::Node(YAML::NodeType::Null);
      break;
    case DocNode::Kind::scalar:
      y = YAML::Node(n.text);
      break;
    case DocNode::Kind::list:
      y = YAML::Node(YAML::NodeType::Sequence);
      for (const DocPtr& i : n.items) y.push_back(to_yaml(*i));
      break;
    case DocNode::Kind::map:
      y = YAML::Node(YAML::NodeType::Map);
      for (const DocNode::Entry& e : n.entries) y.force_insert(to_yaml(*e.key), to_yaml(*e.value));
      break;
  }
  if (!n.tag.empty()) y.SetTag(n.tag);
  if (n.kind == DocNode::Kind::list || n.kind == DocNode::Kind::map)
    y.SetStyle(static_cast<YAML::EmitterStyle::value>(n.style));
  return y;
}

}  // namespace

ParsedStream parse_yaml_stream(const std::string& text, const std::string& file) {
  ParsedStream out;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    TreeBuilder builder(file);
    while (parser.HandleNextDocument(builder)) {
    }
    out.documents = std::move(builder.documents);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "", "valid YAML (" + e.msg + ")");
  }
  return out;
}

DocPtr make_scalar(std::string text, std::string tag, int line) {
  auto n = std::make_shared<DocNode>();
  n->kind = DocNode::Kind::scalar;
  n->line = line;
  n->tag = std::move(tag);
  n->text = std::move(text);
  return n;
}

DocPtr make_number(double value, std::string text) {
  auto n = std::make_shared<DocNode>();
  n->kind = DocNode::Kind::scalar;
  n->tag = "?";
  n->text = std::move(text);
  n->has_number = true;
  n->number = value;
  return n;
}

DocPtr make_null(int line) {
  auto n = std::make_shared<DocNode>();
  n->line = line;
  return n;
}

void emit(YAML::Emitter& out, const DocNode& node) { out << to_yaml(node); }

}  // namespace mrm::io
