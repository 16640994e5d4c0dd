#pragma once
// What a URDF file's text must be before urdfdom (and its XML parser) is handed it: a bounded
// size and element depth (TinyXML parses recursively: 100,000 nested elements overflow the
// stack), XML and not xacro, every number that the loader reads a whole finite number (urdfdom
// drops a <mass value="nan"> or an <inertia> it cannot read without a word and returns the model
// anyway), and links and joints that form one tree (unique names, parent and child links that
// exist, one parent joint per link, no cycle, one root: urdfdom leaks the links of a graph that is
// not a tree when it refuses it). docs/file_formats.md, "Robot file from a URDF".
#include <cstddef>
#include <string>

namespace mrm::io {

inline constexpr std::size_t kMaxUrdfBytes = std::size_t{64} << 20;  // 64 MiB
inline constexpr int kMaxUrdfDepth = 100;                            // nested elements

// Throws InputError at `path` (with the line) for the first problem found; returns when urdfdom
// may be given `xml`.
void prescan_urdf(const std::string& path, const std::string& xml);

}  // namespace mrm::io
