#include "mrm/io/mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrm {

namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

// Attribute-safe text.
std::string xml_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

// Comment-safe text ("--" is not allowed inside an XML comment).
std::string comment_safe(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += ch;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

// One name per module, unique among the joints (MuJoCo names are unique per object type, so
// body, joint and actuator of a module can share it). Falls back to jointN where the model's
// name is empty or repeated.
std::vector<std::string> module_names(const Model& model) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (int i = 0; i < model.dof(); ++i) {
    std::string name = model.modules[static_cast<std::size_t>(i)].name;
    if (name.empty() || seen.count(name) != 0) name = "joint" + std::to_string(i + 1);
    while (seen.count(name) != 0) name += "_";
    seen.insert(name);
    names.push_back(name);
  }
  return names;
}

}  // namespace

std::string export_mjcf(const Model& model, double timestep, const std::string& integrator) {
  return export_mjcf(model, timestep, integrator, MjcfCollision{});
}

std::string export_mjcf(const Model& model, double timestep, const std::string& integrator,
                        const MjcfCollision& collision) {
  if (collision.capsules && !(collision.radius > 0.0 && std::isfinite(collision.radius)))
    throw std::invalid_argument("export_mjcf: the capsule radius must be > 0");
  if (integrator != "RK4" && integrator != "Euler" && integrator != "implicit")
    throw std::invalid_argument("export_mjcf: integrator must be RK4, Euler or implicit, not \"" + integrator + "\"");
  if (!(timestep > 0.0) || !std::isfinite(timestep)) throw std::invalid_argument("export_mjcf: timestep must be > 0");

  const std::vector<std::string> names = module_names(model);
  const int n = model.dof();

  std::string x;
  x += "<mujoco model=\"" + xml_escape(model.name) + "\">\n";
  x += "  <!-- Exported by mrm-ftc from the robot model \"" + comment_safe(model.name) +
       "\" (docs/mujoco_reference.md).\n";
  x += "       armature = rotor_inertia * gear_ratio^2 (kg m^2, joint side); damping = gear_ratio * viscous\n";
  x += "       (N m s/rad, joint side); motor gear = gear_ratio, so ctrl is the MOTOR-side torque (N m).\n";
  x += "       Frames: each body frame is the joint frame, parallel to the base at q = 0; inertial pos is\n";
  x += "       the link COM; quat + diaginertia (principal axes, in the joint frame) the inertia about it.\n";
  x += "       The rated torque limits are not exported (ctrllimited=\"false\"): the plant saturates at\n";
  x += "       its true limits, which a scenario may change. -->\n";
  if (collision.capsules)
    x += "  <!-- Collision geometry: one capsule of radius " + num(collision.radius) +
         " m along each link (contype 1, conaffinity 0:\n       it touches what has conaffinity 1, never the arm "
         "itself), massless. -->\n";

  bool coulomb_or_stribeck = false;
  for (const JointModule& m : model.modules)
    if (m.friction.coulomb != 0.0 || m.friction.stribeck != 0.0) coulomb_or_stribeck = true;
  if (coulomb_or_stribeck) {
    x += "  <!-- NOT REPRESENTED: the model has Coulomb/Stribeck friction (smooth tanh law of the plant).\n";
    x += "       MuJoCo cannot represent it (its frictionloss is a constraint, not this law), so it is\n";
    x += "       left out; only the viscous part is exported, as joint damping. -->\n";
  }
  if (model.rotor_coupling) {
    x += "  <!-- NOT REPRESENTED: rotor_coupling is true. MuJoCo cannot represent the rotor's coupling\n";
    x += "       to the preceding joints' motion (paper Eq. 1); only the reflected rotor inertia is\n";
    x += "       exported, as armature (exact for rotor_coupling: false). -->\n";
  }

  x += "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\" boundmass=\"0\" "
       "boundinertia=\"0\" settotalmass=\"-1\"/>\n";
  x += "  <option timestep=\"" + num(timestep) + "\" gravity=\"" + vec(model.gravity) + "\" integrator=\"" +
       integrator + "\">\n";
  if (collision.capsules)  // contacts (and the equality constraints a scene may add) act
    x += "    <flag contact=\"enable\" constraint=\"enable\" limit=\"disable\" frictionloss=\"disable\" "
         "equality=\"enable\"\n";
  else
    x += "    <flag contact=\"disable\" constraint=\"disable\" limit=\"disable\" frictionloss=\"disable\" "
         "equality=\"disable\"\n";
  x += "          passive=\"enable\" gravity=\"enable\" actuation=\"enable\" clampctrl=\"disable\"/>\n";
  x += "  </option>\n";
  x += "  <default>\n";
  x += "    <joint type=\"hinge\" limited=\"false\" frictionloss=\"0\" stiffness=\"0\" springref=\"0\" ref=\"0\" "
       "armature=\"0\" damping=\"0\"/>\n";
  x += "    <motor ctrllimited=\"false\" forcelimited=\"false\"/>\n";
  x += "  </default>\n";
  x += "  <worldbody>\n";

  std::string indent = "    ";
  for (int i = 0; i < n; ++i) {
    const JointModule& m = model.modules[static_cast<std::size_t>(i)];
    const std::string name = xml_escape(names[static_cast<std::size_t>(i)]);
    const Eigen::Matrix3d& I = m.inertia;
    x += indent + "<body name=\"" + name + "\" pos=\"" + vec(m.origin) + "\">\n";
    const std::string in = indent + "  ";
    x += in + "<inertial pos=\"" + vec(m.com) + "\" mass=\"" + num(m.mass) + "\" ";
    if (I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0 && I(1, 0) == 0.0 && I(2, 0) == 0.0 && I(2, 1) == 0.0) {
      // Exactly diagonal: the inertial frame is the joint frame.
      x += "diaginertia=\"" + num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + "\"/>\n";
    } else {
      // Principal axes computed here rather than fullinertia: MuJoCo 2.2.2's compiler
      // diagonalizes fullinertia only to about 1e-7 relative (errors of a few 1e-10 kg m^2 measured
      // on link inertias of 1e-3 to 1e-2 kg m^2), while this keeps the exported tensor exact to
      // round-off. fullinertia (order Ixx Iyy Izz Ixy Ixz Iyz) is given in a comment.
      const Eigen::Matrix3d sym = 0.5 * (I + I.transpose());
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym);
      Eigen::Matrix3d V = es.eigenvectors();
      if (V.determinant() < 0.0) V.col(2) = -V.col(2);
      const Eigen::Quaterniond qi(V);
      const Eigen::Vector3d& d = es.eigenvalues();
      x += "quat=\"" + num(qi.w()) + " " + num(qi.x()) + " " + num(qi.y()) + " " + num(qi.z()) + "\" diaginertia=\"" +
           num(d[0]) + " " + num(d[1]) + " " + num(d[2]) + "\"/>\n";
      x += in + "<!-- fullinertia=\"" + num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) +
           " " + num(I(0, 2)) + " " + num(I(1, 2)) + "\" -->\n";
    }
    const double armature = m.rotor_inertia * m.gear_ratio * m.gear_ratio;
    const double damping = m.gear_ratio * m.friction.viscous;
    x += in + "<joint name=\"" + name + "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" + vec(m.axis) + "\" armature=\"" +
         num(armature) + "\" damping=\"" + num(damping) + "\" limited=\"false\" frictionloss=\"0\"/>\n";
    if (collision.capsules) {
      // Along the link: from the joint to the next joint's origin (the last link: to twice its
      // COM, its far end if the COM is mid-link). Massless (the inertial above is the link's).
      const Eigen::Vector3d end = i + 1 < n ? model.modules[static_cast<std::size_t>(i) + 1].origin : 2.0 * m.com;
      if (end.norm() > collision.radius)  // else a sphere at the joint
        x += in + "<geom name=\"" + name + "_capsule\" type=\"capsule\" fromto=\"0 0 0 " + vec(end) + "\" size=\"" +
             num(collision.radius) + "\" mass=\"0\" contype=\"1\" conaffinity=\"0\"/>\n";
      else
        x += in + "<geom name=\"" + name + "_capsule\" type=\"sphere\" size=\"" + num(collision.radius) +
             "\" mass=\"0\" contype=\"1\" conaffinity=\"0\"/>\n";
    }
    indent += "  ";
  }
  for (int i = n - 1; i >= 0; --i) {
    indent.resize(indent.size() - 2);
    x += indent + "</body>\n";
  }
  x += "  </worldbody>\n";
  x += "  <actuator>\n";
  for (int i = 0; i < n; ++i) {
    const JointModule& m = model.modules[static_cast<std::size_t>(i)];
    const std::string name = xml_escape(names[static_cast<std::size_t>(i)]);
    x += "    <motor name=\"" + name + "\" joint=\"" + name + "\" gear=\"" + num(m.gear_ratio) +
         "\" ctrllimited=\"false\" forcelimited=\"false\"/>\n";
  }
  x += "  </actuator>\n";
  x += "</mujoco>\n";
  return x;
}

}  // namespace mrm
