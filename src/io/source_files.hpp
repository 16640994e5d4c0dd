#pragma once
// Private to the loaders: the files that loads read, each read and parsed once. A campaign loads
// its base scenario once per episode and controller (on several threads): with one SourceFiles
// for all of them, the scenario file, its robot file and the URDF that names are read from disk
// and parsed only at their first use; every later load starts from the parsed document (whose
// nodes are immutable and shared, document.hpp). Thread-safe.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "yaml_reader.hpp"

namespace mrm::io {

class SourceFiles {
 public:
  // The parsed YAML document of the file at `path` (read_text_file + parse_document with `what`
  // and `keys` for the messages); a file that cannot be read or parsed throws InputError each time.
  Value document(const std::string& path, const std::string& what, const std::string& keys);
  // The digest of every file (or text) read through here, by path: a load's Scenario::sources.
  std::vector<SourceDigest> digests() const;
  // Records the bytes of a file read outside document() (a URDF).
  void record_digest(const std::string& path, const std::string& bytes);

  // A YAML document given as text (a scenario from memory), kept under `label` like a file.
  void add_text(const std::string& label, const std::string& text, const std::string& what, const std::string& keys);

  // A path that `resolve` finds (e.g. a robot: a file beside the scenario or a shipped model's),
  // looked up once per `key` (so that later loads touch no file at all).
  std::string resolved(const std::string& key, const std::function<std::string()>& resolve) {
    return *parsed<std::string>("resolved:" + key, [&] { return std::make_shared<const std::string>(resolve()); });
  }

  // Something parsed from the file at `path` by `make` (e.g. a URDF model), made at its first use.
  template <class T>
  std::shared_ptr<const T> parsed(const std::string& path, const std::function<std::shared_ptr<const T>()>& make) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = parsed_.find(path);
    if (it == parsed_.end()) it = parsed_.emplace(path, std::shared_ptr<const void>(make())).first;
    return std::static_pointer_cast<const T>(it->second);
  }

 private:
  std::mutex mutex_;
  mutable std::mutex digest_mutex_;  // its own: parsed()'s make() records a digest under mutex_
  std::map<std::string, std::string> digests_;
  std::map<std::string, Value> documents_;
  std::map<std::string, std::shared_ptr<const void>> parsed_;
};

}  // namespace mrm::io
