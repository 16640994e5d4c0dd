#include "source_files.hpp"

#include "mrm/core/hashing.hpp"

namespace mrm::io {

Value SourceFiles::document(const std::string& path, const std::string& what, const std::string& keys) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = documents_.find(path);
    if (it != documents_.end()) return it->second;
  }
  // Read and parsed outside the lock (two threads may both parse a file the first time: the same
  // document either way).
  const std::string text = read_text_file(path, what);
  Value doc = parse_document(text, path, what, keys);
  record_digest(path, text);
  std::lock_guard<std::mutex> lock(mutex_);
  return documents_.emplace(path, std::move(doc)).first->second;
}

void SourceFiles::add_text(const std::string& label, const std::string& text, const std::string& what,
                           const std::string& keys) {
  Value doc = parse_document(text, label, what, keys);
  record_digest(label, text);
  std::lock_guard<std::mutex> lock(mutex_);
  documents_.insert_or_assign(label, std::move(doc));
}

void SourceFiles::record_digest(const std::string& path, const std::string& bytes) {
  std::string digest = sha256_hex(bytes);
  std::lock_guard<std::mutex> lock(digest_mutex_);
  digests_.insert_or_assign(path, std::move(digest));
}

std::vector<SourceDigest> SourceFiles::digests() const {
  std::lock_guard<std::mutex> lock(digest_mutex_);
  std::vector<SourceDigest> out;
  for (const auto& [path, digest] : digests_) out.push_back(SourceDigest{path, digest});
  return out;
}

}  // namespace mrm::io
