// Robot files of the URDF form: kinematics and link inertia from a URDF (parsed by urdfdom),
// motors and friction from the robot file. The chain base_link -> tip_link becomes the modules
// (one per revolute/continuous joint); every other link of base_link's subtree (fixed joints,
// branches, everything past tip_link, all locked at zero) is lumped exactly into the module that
// carries it. The URDF's frames are converted into the model's convention (every joint frame
// parallel to the base frame at q = 0, docs/model.md): with S_i the base-frame rotation of URDF
// joint frame i at q = 0, the URDF's rotation R_i(q) equals the model's R_i(q) * S_i, so axes,
// COMs and inertias are rotated once by S_i and the dynamics are the same to round-off.
// What each URDF element becomes: docs/file_formats.md, "Robot file from a URDF".
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mrm/core/input_error.hpp"
#include "mrm/core/words.hpp"
#include "robot_parts.hpp"
#include "source_files.hpp"
#include "urdf_prescan.hpp"
#include "yaml_reader.hpp"

namespace mrm::io {
namespace {

const std::vector<std::string> kUrdfRobotKeys = {
    "name",   "gravity",           "rotor_coupling",  "urdf",           "base_link", "tip_link", "motor", "friction",
    "joints", "use_urdf_dynamics", "use_urdf_effort", "balance_inertia"};

std::string in_quotes(const std::string& s) { return "\"" + s + "\""; }

// ---------------------------------------------------------------------------------------------
// Where things are in the URDF text (urdfdom keeps no line numbers)

struct UrdfText {
  std::string path;  // as the robot file resolves it
  std::string xml;

  // 1-based line of the element <tag ... name="NAME" ...> outside comments; 0 when not found.
  int line_of(const std::string& tag, const std::string& name) const {
    const std::string open = "<" + tag;
    std::size_t pos = 0;
    while ((pos = xml.find('<', pos)) != std::string::npos) {
      if (xml.compare(pos, 4, "<!--") == 0) {
        const std::size_t end = xml.find("-->", pos);
        if (end == std::string::npos) return 0;
        pos = end + 3;
        continue;
      }
      const std::size_t end = xml.find('>', pos);
      if (end == std::string::npos) return 0;
      const char after = pos + open.size() < xml.size() ? xml[pos + open.size()] : '\0';
      if (xml.compare(pos, open.size(), open) == 0 &&
          (after == ' ' || after == '\t' || after == '\n' || after == '\r')) {
        const std::string element = xml.substr(pos, end - pos);
        for (const char q : {'"', '\''})
          for (const std::string sep : {"name=", "name ="})
            if (element.find(sep + q + name + q) != std::string::npos)
              return 1 +
                     static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
      }
      pos = end;
    }
    return 0;
  }

  // "FILE:LINE: TAG "NAME": EXPECTED"
  [[noreturn]] void fail(const std::string& tag, const std::string& name, const std::string& expected) const {
    throw InputError(path, line_of(tag, name), tag + " " + in_quotes(name), expected);
  }
};

// urdfdom reports problems through console_bridge (which would print them); collect them instead.
class CollectErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

// The message urdfdom gave for a file it refused, at the line of the first element it names
// ("joint [j2] ...", "link 'a' ...") or, for broken XML, where TinyXML stopped.
[[noreturn]] void fail_parse(const UrdfText& u, const std::vector<std::string>& errors) {
  const std::string what =
      errors.empty() ? std::string("urdfdom refused it without a message") : excerpt(join(errors, "; "), 200);
  TiXmlDocument doc;
  doc.Parse(u.xml.c_str());
  if (doc.Error())
    throw InputError(u.path, doc.ErrorRow(), "", std::string("well-formed XML (") + doc.ErrorDesc() + ")");
  for (const std::string& e : errors)
    for (std::size_t open = e.find_first_of("['"); open != std::string::npos; open = e.find_first_of("['", open + 1)) {
      const std::size_t close = e.find_first_of("]'", open + 1);
      if (close == std::string::npos) break;
      const std::string name = e.substr(open + 1, close - open - 1);
      for (const std::string tag : {"joint", "link"})
        if (const int line = u.line_of(tag, name); line > 0)
          throw InputError(u.path, line, tag + " " + in_quotes(name), "a valid URDF element (urdfdom: " + what + ")");
      open = close;
    }
  throw InputError(u.path, 0, "", "a valid URDF (urdfdom: " + what + ")");
}

urdf::ModelInterfaceSharedPtr parse_urdf(const UrdfText& u) {
  static std::mutex console_mutex;  // console_bridge's output handler is global
  CollectErrors collect;
  urdf::ModelInterfaceSharedPtr model;
  {
    const std::lock_guard<std::mutex> lock(console_mutex);
    console_bridge::useOutputHandler(&collect);
    try {
      model = urdf::parseURDF(u.xml);
    } catch (const std::exception& e) {  // e.g. a version attribute it cannot read
      collect.errors.push_back(e.what());
      model.reset();
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) fail_parse(u, collect.errors);
  // urdfdom's links own their children (shared_ptr), so a file whose joints form a cycle (which
  // urdfdom accepts; check_is_tree rejects it) gives a model that never frees its links. The
  // returned pointer's owner breaks those links when the last copy goes.
  struct LinkCycleBreaker {
    urdf::ModelInterfaceSharedPtr model;
    ~LinkCycleBreaker() {
      if (!model) return;
      for (auto& [name, link] : model->links_) {
        link->child_links.clear();
        link->child_joints.clear();
      }
    }
  };
  auto owner = std::make_shared<LinkCycleBreaker>();
  owner->model = std::move(model);
  return urdf::ModelInterfaceSharedPtr(owner, owner->model.get());
}

// ---------------------------------------------------------------------------------------------
// Geometry

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

bool is_module_joint(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
}

std::string joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

// One rigid body being lumped: mass, first moment and second moment about the base origin.
struct Lump {
  double mass = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();        // sum m c
  Eigen::Matrix3d rot_inertia = Eigen::Matrix3d::Zero();  // sum of the bodies' own inertias (base axes)
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();       // sum m c c^T
  std::vector<std::string> links;

  // A link of mass m, COM c, inertia I about its COM (all in base coordinates).
  void add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I) {
    mass += m;
    first += m * c;
    rot_inertia += I;
    second += m * c * c.transpose();
  }
  Eigen::Vector3d com() const { return first / mass; }
  // Parallel-axis theorem: sum of I_l + m_l (|c_l - C|^2 E - (c_l - C)(c_l - C)^T), written
  // with the sums above: sum m (c - C)(c - C)^T = second - M C C^T.
  Eigen::Matrix3d inertia_about_com() const {
    const Eigen::Vector3d C = com();
    const Eigen::Matrix3d spread = second - mass * C * C.transpose();
    return rot_inertia + spread.trace() * Eigen::Matrix3d::Identity() - spread;
  }
};

// ---------------------------------------------------------------------------------------------
// The tree

struct Tree {
  const urdf::ModelInterface& model;
  const UrdfText& text;

  urdf::LinkConstSharedPtr link(const std::string& name) const { return model.getLink(name); }

  std::vector<std::string> link_names() const {
    std::vector<std::string> names;
    for (const auto& [n, l] : model.links_) names.push_back(n);
    return names;
  }

  // URDF is a tree: each link the child of at most one joint, and no loop (urdfdom checks
  // neither; a loop would otherwise make the walks below endless).
  void check_is_tree() const {
    std::map<std::string, std::string> parent_joint;
    for (const auto& [name, j] : model.joints_) {
      auto [it, fresh] = parent_joint.emplace(j->child_link_name, name);
      if (!fresh)
        text.fail("joint", name,
                  "a tree (each link the child of one joint); link " + in_quotes(j->child_link_name) +
                      " is also the child of joint " + in_quotes(it->second) + " (a closed loop or cycle)");
    }
    for (const auto& [name, l] : model.links_) {
      std::size_t steps = 0;
      for (auto p = l->getParent(); p; p = p->getParent())
        if (++steps > model.links_.size())
          text.fail("link", name,
                    "a tree without cycles; following the parents of link " + in_quotes(name) +
                        " comes back to it (joint " + in_quotes(l->parent_joint->name) + " closes a cycle)");
    }
  }

  // Whether the subtree below `l` holds a joint that is not fixed.
  bool has_movable_below(const urdf::Link& l) const {
    for (const auto& j : l.child_joints) {
      if (j->type != urdf::Joint::FIXED) return true;
      if (auto c = link(j->child_link_name); c && has_movable_below(*c)) return true;
    }
    return false;
  }
};

// ---------------------------------------------------------------------------------------------
// The robot file's options for the URDF

struct Options {
  bool use_urdf_dynamics = false;
  bool use_urdf_effort = false;
  bool balance_inertia = false;
};

// A link's own inertia tensor about its COM in its inertial frame, checked (mass >= 0, a
// massless link carries no inertia, triangle inequality) and balanced where asked.
Eigen::Matrix3d checked_link_inertia(const urdf::Link& l, const UrdfText& u, const Options& opt) {
  const urdf::Inertial& in = *l.inertial;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!std::isfinite(in.mass) || !I.allFinite()) u.fail("link", l.name, "finite <inertial> mass and inertia values");
  if (in.mass < 0.0) u.fail("link", l.name, "an <inertial> mass >= 0 (kg); got " + short_number(in.mass));
  if (in.mass == 0.0) {
    if (I.cwiseAbs().maxCoeff() != 0.0)
      u.fail("link", l.name,
             "a link with mass 0 to have inertia 0 (a massless frame); its <inertia> is not zero. "
             "Give the link its mass, or zero inertia");
    return I;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d& p = es.eigenvalues();  // ascending
  const bool triangle = es.info() == Eigen::Success && p[0] >= -kTriangleTolerance * p.cwiseAbs().sum() &&
                        p[0] + p[1] >= p[2] - kTriangleTolerance * p.cwiseAbs().sum();
  if (triangle) return I;
  if (opt.balance_inertia) return (I.trace() / 3.0) * Eigen::Matrix3d::Identity();  // MuJoCo's balanceinertia
  u.fail("link", l.name,
         "an <inertia> whose principal moments are >= 0 and satisfy the triangle inequality (each at most the sum "
         "of the other two), as every rigid body's do; its principal moments are " +
             short_number(p[0]) + ", " + short_number(p[1]) + ", " + short_number(p[2]) +
             ". To replace such inertias by their mean principal moment (as MuJoCo's balanceinertia), set "
             "balance_inertia: true in the robot file");
}

// What a module gets from its URDF joint before the robot file's motor and friction.
struct ChainJoint {
  urdf::JointConstSharedPtr joint;
  Eigen::Isometry3d frame;  // the URDF joint (= child link) frame at q = 0, base coordinates
  Lump body;
};

// A URDF file's text (for the lines of messages) and urdfdom's model of it, parsed once.
struct UrdfSource {
  UrdfText text;
  urdf::ModelInterfaceSharedPtr model;
};

Options read_options(const Map& top) {
  Options opt;
  if (auto v = top.get("use_urdf_dynamics")) opt.use_urdf_dynamics = read_bool(*v);
  if (auto v = top.get("use_urdf_effort")) opt.use_urdf_effort = read_bool(*v);
  if (auto v = top.get("balance_inertia")) opt.balance_inertia = read_bool(*v);
  return opt;
}

// The URDF file the robot file names (relative to it), read and parsed once per `files`.
std::shared_ptr<const UrdfSource> urdf_source(const Map& top, const std::string& robot_file, SourceFiles& files) {
  namespace fs = std::filesystem;
  const Value uv = top.require("urdf", "a URDF file path (relative to this robot file)");
  const std::string rel = read_path(uv, "a URDF file path (relative to this robot file)");
  const fs::path urdf_path = (fs::path(robot_file).parent_path() / rel).lexically_normal();
  return files.parsed<UrdfSource>(urdf_path.string(), [&] {
    std::error_code ec;
    if (!fs::is_regular_file(urdf_path, ec))
      uv.fail("an existing URDF file (path relative to this robot file); got \"" + rel + "\", and " +
              urdf_path.string() + " is not a file");
    if (urdf_path.extension() == ".xacro")
      uv.fail(
          "a URDF file; got a xacro file (xacro macros), which must be expanded first: "
          "`xacro FILE.xacro > FILE.urdf`, then name the .urdf");
    auto s = std::make_shared<UrdfSource>();
    s->text = UrdfText{urdf_path.string(), read_text_file(urdf_path.string(), "URDF file", kMaxUrdfBytes)};
    files.record_digest(urdf_path.string(), s->text.xml);
    prescan_urdf(s->text.path, s->text.xml);
    s->model = parse_urdf(s->text);
    return std::shared_ptr<const UrdfSource>(std::move(s));
  });
}

// The chain's links from base_link (default: the URDF's root) to tip_link (default: following the
// one branch that moves), base first.
std::vector<urdf::LinkConstSharedPtr> chain_links(const Map& top, const Tree& tree) {
  const UrdfText& u = tree.text;
  auto read_link = [&](const char* key, const std::string& what) -> urdf::LinkConstSharedPtr {
    const Value v = *top.get(key);
    const std::string name = read_string(v, "a link name of " + u.path + " (" + what + ")");
    auto l = tree.link(name);
    if (!l)
      v.fail("a link of " + u.path + " (" + what + "); it has no link \"" + name +
             "\" (links: " + join(tree.link_names()) + ")");
    return l;
  };
  urdf::LinkConstSharedPtr base =
      top.has("base_link") ? read_link("base_link", "where the chain starts") : tree.model.getRoot();
  urdf::LinkConstSharedPtr tip;
  if (top.has("tip_link")) {
    tip = read_link("tip_link", "where the chain ends");
  } else {  // follow the one branch that moves
    tip = base;
    for (;;) {
      std::vector<std::string> moving;
      urdf::LinkConstSharedPtr next;
      for (const auto& j : tip->child_joints) {
        auto c = tree.link(j->child_link_name);
        if (j->type != urdf::Joint::FIXED || tree.has_movable_below(*c)) {
          moving.push_back(in_quotes(c->name) + " (joint " + in_quotes(j->name) + ")");
          next = c;
        }
      }
      if (moving.size() > 1)
        throw InputError(top.where_of("tip_link"), "missing; expected the link where the chain ends: the tree of " +
                                                       u.path + " branches at link " + in_quotes(tip->name) + " into " +
                                                       join(moving) + ", each with movable joints");
      if (!next) break;
      tip = next;
    }
  }

  // The chain's links, base first.
  std::vector<urdf::LinkConstSharedPtr> chain{tip};
  while (chain.back() != base) {
    auto p = chain.back()->getParent();
    if (!p)
      throw InputError(top.where_of("tip_link"), "a link below base_link " + in_quotes(base->name) + " in " + u.path +
                                                     "; link " + in_quotes(tip->name) + " is not below it");
    chain.push_back(p);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// The names of the chain's movable joints (the modules); mimic joints and joint types that are
// not modules are refused.
std::set<std::string> module_joints(const std::vector<urdf::LinkConstSharedPtr>& chain, const UrdfText& u) {
  const auto& base = chain.front();
  const auto& tip = chain.back();
  std::set<std::string> module_joint_names;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const auto& j = chain[k]->parent_joint;
    if (j->mimic)
      u.fail("joint", j->name,
             "a joint of its own on the chain from " + base->name + " to " + tip->name + "; it has <mimic joint=\"" +
                 j->mimic->joint_name + "\"> (mimic joints are not modules)");
    if (is_module_joint(*j)) {
      module_joint_names.insert(j->name);
    } else if (j->type != urdf::Joint::FIXED) {
      u.fail("joint", j->name,
             "a revolute, continuous or fixed joint on the chain from " + base->name + " to " + tip->name +
                 " (modules are revolute); got a " + joint_type_name(j->type) + " joint");
    }
  }
  if (module_joint_names.empty())
    throw InputError(u.path, u.line_of("link", tip->name), "link " + in_quotes(tip->name),
                     "a chain from link " + in_quotes(base->name) + " to link " + in_quotes(tip->name) +
                         " with at least one revolute or continuous joint; it has none");

  return module_joint_names;
}

// Walks base_link's subtree at q = 0: link frames in base coordinates, each link's body into the
// module of the last movable chain joint above it (links before the first are the ground). The
// modules' joints in chain order, with their bodies.
std::vector<ChainJoint> lumped_modules(const std::vector<urdf::LinkConstSharedPtr>& chain,
                                       const std::set<std::string>& module_joint_names, const Tree& tree,
                                       const Options& opt) {
  const UrdfText& u = tree.text;
  const auto& base = chain.front();
  const auto& tip = chain.back();
  std::set<std::string> on_chain;
  for (const auto& l : chain) on_chain.insert(l->name);
  std::vector<ChainJoint> joints;
  struct Visit {
    urdf::LinkConstSharedPtr link;
    Eigen::Isometry3d frame;
    int module;  // -1: ground
  };
  std::vector<Visit> stack{{base, Eigen::Isometry3d::Identity(), -1}};
  while (!stack.empty()) {
    const Visit v = stack.back();
    stack.pop_back();
    if (v.module >= 0 && v.link->inertial) {
      const Eigen::Matrix3d I_local = checked_link_inertia(*v.link, u, opt);
      const Eigen::Isometry3d inertial = v.frame * to_eigen(v.link->inertial->origin);
      const Eigen::Matrix3d R = inertial.linear();
      joints[static_cast<std::size_t>(v.module)].body.add(v.link->inertial->mass, inertial.translation(),
                                                          R * I_local * R.transpose());
    }
    if (v.module >= 0) joints[static_cast<std::size_t>(v.module)].body.links.push_back(in_quotes(v.link->name));
    for (const auto& j : v.link->child_joints) {
      auto c = tree.link(j->child_link_name);
      const Eigen::Isometry3d frame = v.frame * to_eigen(j->parent_to_joint_origin_transform);
      int module = v.module;
      if (j->mimic && module_joint_names.count(j->mimic->joint_name) != 0)
        u.fail("joint", j->name,
               "a joint locked at zero (it is off the chain from " + base->name + " to " + tip->name +
                   "); it has <mimic joint=\"" + j->mimic->joint_name +
                   "\">, a module, so it would move. Make it fixed or put it on the chain");
      if (on_chain.count(c->name) != 0 && module_joint_names.count(j->name) != 0) {
        module = static_cast<int>(joints.size());
        joints.push_back(ChainJoint{j, frame, {}});
      }
      stack.push_back({c, frame, module});
    }
  }

  return joints;
}

// Per-joint overrides of the motor and friction, keyed by URDF joint name (each a chain module).
std::map<std::string, Map> joint_overrides(const Map& top, const std::vector<ChainJoint>& joints,
                                           const std::set<std::string>& module_joint_names, const UrdfText& u) {
  std::map<std::string, Map> overrides;
  if (auto jv = top.get("joints")) {
    const Map jm(*jv, "a map from URDF joint names of the chain to {motor, friction}");
    std::vector<std::string> chain_names;
    chain_names.reserve(joints.size());
    for (const auto& cj : joints) chain_names.push_back(cj.joint->name);
    for (const auto& e : jm.entries()) {
      if (module_joint_names.count(e.name) == 0)
        jm.restrict_keys(chain_names, "naming a revolute or continuous joint of the chain in " + u.path);
      overrides.emplace(e.name, Map(e.value, {"motor", "friction"}, "a map {motor, friction}"));
    }
  }
  return overrides;
}

void forbid_with(const Map& m, const char* key, const char* option) {
  if (auto v = m.get(key))
    v->fail(std::string("not given when ") + option + " is true (the URDF gives it); remove one of the two");
}

const char* const kFrictionMap = "a map {viscous, coulomb, stribeck, stribeck_decay, smoothing_velocity}";

// The motor every joint gets (complete; torque_limits come from the URDF with use_urdf_effort), and
// the shared friction.
Map shared_motor(const Map& top, const Options& opt) {
  Map motor(top.require("motor", "a map {rotor_inertia, gear_ratio, torque_limits} (given to every joint)"), kMotorKeys,
            "a map {rotor_inertia, gear_ratio, torque_limits}");
  const std::optional<Value> friction = top.get("friction");
  // The shared motor is complete (torque_limits come from the URDF with use_urdf_effort).
  (void)motor.require("rotor_inertia", "a finite number > 0 (kg m^2)");
  (void)motor.require("gear_ratio", "a finite number > 0");
  if (opt.use_urdf_effort)
    forbid_with(motor, "torque_limits", "use_urdf_effort");
  else
    (void)motor.require("torque_limits",
                        "a list [min, max] of 2 numbers with min < max (N m, motor side), or use_urdf_effort: true");
  if (friction && opt.use_urdf_dynamics) {
    const Map f(*friction, kFrictionKeys, kFrictionMap);
    forbid_with(f, "viscous", "use_urdf_dynamics");
    forbid_with(f, "coulomb", "use_urdf_dynamics");
  }

  return motor;
}

// Module i from its chain joint: kinematics and the lumped body from the URDF, then the motor and
// friction (shared, then the joint's overrides, then what the URDF gives when asked).
JointModule module_of(const std::vector<ChainJoint>& joints, std::size_t i, const Map& motor,
                      const std::optional<Value>& friction, const std::map<std::string, Map>& overrides,
                      const UrdfText& u, const Options& opt) {
  const ChainJoint& cj = joints[i];
  const urdf::Joint& j = *cj.joint;
  JointModule mod;
  mod.name = j.name;
  const Eigen::Vector3d axis_local(j.axis.x, j.axis.y, j.axis.z);
  if (!(axis_local.norm() > 0.0) || !axis_local.allFinite()) u.fail("joint", j.name, "a non-zero <axis xyz>");
  mod.axis = (cj.frame.linear() * axis_local).normalized();
  const Eigen::Vector3d previous =
      i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(joints[i - 1].frame.translation());
  mod.origin = cj.frame.translation() - previous;
  if (!(cj.body.mass > 0.0))
    u.fail("joint", j.name,
           "a module with mass: the links its joint moves (" + join(cj.body.links) +
               ") have mass 0 in total; give them <inertial> masses");
  mod.mass = cj.body.mass;
  mod.com = cj.body.com() - cj.frame.translation();
  mod.inertia = cj.body.inertia_about_com();
  mod.inertia = 0.5 * (mod.inertia + mod.inertia.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(mod.inertia, Eigen::EigenvaluesOnly);
  if (!(es.eigenvalues()[0] > 0.0))
    u.fail("joint", j.name,
           "a module whose rigid body (links " + join(cj.body.links) +
               ") has a positive definite inertia; its smallest principal moment is " +
               short_number(es.eigenvalues()[0]) + " (a point mass or a line of masses)");

  read_motor(motor, mod, false);
  if (friction) read_friction(Map(*friction, kFrictionKeys, kFrictionMap), mod.friction);
  if (auto o = overrides.find(j.name); o != overrides.end()) {
    if (auto mv = o->second.get("motor")) {
      const Map m(*mv, kMotorKeys, "a map {rotor_inertia, gear_ratio, torque_limits}");
      if (opt.use_urdf_effort) forbid_with(m, "torque_limits", "use_urdf_effort");
      read_motor(m, mod, false);
    }
    if (auto fv = o->second.get("friction")) {
      const Map f(*fv, kFrictionKeys, kFrictionMap);
      if (opt.use_urdf_dynamics) {
        forbid_with(f, "viscous", "use_urdf_dynamics");
        forbid_with(f, "coulomb", "use_urdf_dynamics");
      }
      read_friction(f, mod.friction);
    }
  }
  // <dynamics> and <limit effort> are joint side; the model's friction and limits motor side.
  if (opt.use_urdf_dynamics) {
    mod.friction.viscous = j.dynamics ? j.dynamics->damping / mod.gear_ratio : 0.0;
    mod.friction.coulomb = j.dynamics ? j.dynamics->friction / mod.gear_ratio : 0.0;
    if (!(mod.friction.viscous >= 0.0) || !(mod.friction.coulomb >= 0.0))
      u.fail("joint", j.name, "<dynamics damping friction> >= 0 (use_urdf_dynamics is true)");
  }
  if (opt.use_urdf_effort) {
    if (!j.limits || !(j.limits->effort > 0.0))
      u.fail("joint", j.name,
             "<limit effort> > 0 (N m, joint side), since use_urdf_effort is true; got " +
                 (j.limits ? short_number(j.limits->effort) : std::string("no <limit>")));
    mod.rated_torque_min = -j.limits->effort / mod.gear_ratio;
    mod.rated_torque_max = j.limits->effort / mod.gear_ratio;
  }
  return mod;
}

}  // namespace

// The URDF form of a robot file, step by step: options, the URDF, the chain, its modules and
// their bodies, the motors and friction, and each module.
Model read_urdf_robot(const Map& top, const std::string& robot_file, SourceFiles& files) {
  top.restrict_keys(kUrdfRobotKeys, "of a robot file with `urdf`");
  Model model;
  read_robot_header(top, model);
  const Options opt = read_options(top);
  const std::shared_ptr<const UrdfSource> source = urdf_source(top, robot_file, files);
  const UrdfText& u = source->text;
  const Tree tree{*source->model, u};
  tree.check_is_tree();
  const std::vector<urdf::LinkConstSharedPtr> chain = chain_links(top, tree);
  const std::set<std::string> module_joint_names = module_joints(chain, u);
  const std::vector<ChainJoint> joints = lumped_modules(chain, module_joint_names, tree, opt);
  const std::map<std::string, Map> overrides = joint_overrides(top, joints, module_joint_names, u);
  const Map motor = shared_motor(top, opt);
  const std::optional<Value> friction = top.get("friction");
  for (std::size_t i = 0; i < joints.size(); ++i)
    model.modules.push_back(module_of(joints, i, motor, friction, overrides, u, opt));
  if (const std::string problem = check_model(model); !problem.empty()) throw InputError(u.path, 0, "", problem);
  return model;
}

}  // namespace mrm::io
