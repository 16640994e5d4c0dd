#pragma once
// Private parts of the robot-file loader shared by its two forms: a list of `modules`
// (robot_file.cpp) and a URDF plus motors (urdf_robot.cpp). Not installed.
#include <Eigen/Core>
#include <string>

#include "mrm/io/overrides.hpp"
#include "mrm/multibody/model.hpp"
#include "yaml_reader.hpp"

namespace mrm::io {

class SourceFiles;

// |norm(axis) - 1| allowed before an axis is rejected as "not a unit vector"; within it the
// axis is normalized (so that values rounded to a few digits, e.g. 0.7071, are accepted).
inline constexpr double kAxisNormTolerance = 1e-6;
// Principal moments must satisfy a + b >= c - kTriangleTolerance * (a + b + c).
inline constexpr double kTriangleTolerance = 1e-6;

// A number for messages (6 significant digits).
std::string short_number(double x);

// The keys every robot file has: name (required), gravity, rotor_coupling.
void read_robot_header(const Map& top, Model& model);

// A `motor` map's keys into `mod`. all_required: each key must be there (a module's motor);
// otherwise only the keys present are read (URDF robots: shared `motor`, then per-joint overrides).
void read_motor(const Map& motor, JointModule& mod, bool all_required);
// A `friction` map's keys (each optional) into `f`.
void read_friction(const Map& friction, Friction& f);
// Map keys of `motor` and `friction`.
extern const std::vector<std::string> kMotorKeys;
extern const std::vector<std::string> kFrictionKeys;

// The URDF form of a robot file (top has the key `urdf`); `robot_file` is the file's path, the
// URDF path is relative to its directory; the URDF is read and parsed once per `files`.
// urdf_robot.cpp, docs/file_formats.md.
Model read_urdf_robot(const Map& top, const std::string& robot_file, SourceFiles& files);

// A robot file (either form) with the overrides whose paths start with "robot.", its files read
// through `files`.
Model read_robot(const std::string& path, const std::vector<ScenarioOverride>& overrides, SourceFiles& files);

}  // namespace mrm::io
