#include "source_files.hpp"

namespace mrm::io {

Value SourceFiles::document(const std::string& path, const std::string& what, const std::string& keys) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = documents_.find(path);
    if (it != documents_.end()) return it->second;
  }
  // Read and parsed outside the lock (two threads may both parse a file the first time: the same
  // document either way).
  Value doc = parse_document(read_text_file(path, what), path, what, keys);
  std::lock_guard<std::mutex> lock(mutex_);
  return documents_.emplace(path, std::move(doc)).first->second;
}

void SourceFiles::add_text(const std::string& label, const std::string& text, const std::string& what,
                           const std::string& keys) {
  Value doc = parse_document(text, label, what, keys);
  std::lock_guard<std::mutex> lock(mutex_);
  documents_.insert_or_assign(label, std::move(doc));
}

}  // namespace mrm::io
