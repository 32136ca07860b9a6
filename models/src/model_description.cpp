#include "mmmsim/models/model_description.hpp"

#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

namespace mmmsim::models {

namespace {

void require(bool ok, const std::string& model, const std::string& message) {
  if (!ok) throw std::invalid_argument("model '" + model + "': " + message);
}

bool finiteVec(const Eigen::Vector3d& v) { return v.allFinite(); }

// Depth-first pre-order of the bodies, children in the order given; parents remapped.
std::vector<BodyDesc> depthFirst(const std::string& model, std::vector<BodyDesc> bodies) {
  const int n = static_cast<int>(bodies.size());
  std::vector<std::vector<int>> children(static_cast<size_t>(n));
  std::vector<int> roots;
  for (int i = 0; i < n; ++i) {
    const int p = bodies[static_cast<size_t>(i)].parent;
    require(p >= -1 && p < i, model, "body '" + bodies[static_cast<size_t>(i)].name + "' has parent index " +
                                         std::to_string(p) + " (parents must come before their children)");
    (p < 0 ? roots : children[static_cast<size_t>(p)]).push_back(i);
  }
  std::vector<int> order;
  order.reserve(static_cast<size_t>(n));
  std::function<void(int)> visit = [&](int i) {
    order.push_back(i);
    for (int c : children[static_cast<size_t>(i)]) visit(c);
  };
  for (int r : roots) visit(r);
  std::vector<int> new_index(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) new_index[static_cast<size_t>(order[static_cast<size_t>(k)])] = k;
  std::vector<BodyDesc> out;
  out.reserve(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    BodyDesc b = std::move(bodies[static_cast<size_t>(order[static_cast<size_t>(k)])]);
    if (b.parent >= 0) b.parent = new_index[static_cast<size_t>(b.parent)];
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace

Eigen::Quaterniond quatFromMatrix(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

ModelDescription::ModelDescription(ModelSpec spec) : spec_(std::move(spec)) {
  const std::string& m = spec_.name;
  require(!m.empty(), "?", "the model has no name");
  spec_.bodies = depthFirst(m, std::move(spec_.bodies));
  std::set<std::string> bodies, joints, geoms, sites, cameras;
  for (size_t bi = 0; bi < spec_.bodies.size(); ++bi) {
    BodyDesc& b = spec_.bodies[bi];
    require(!b.name.empty(), m, "body " + std::to_string(bi) + " has no name");
    require(bodies.insert(b.name).second, m, "duplicate body name '" + b.name + "'");
    require(finiteVec(b.pos) && b.quat.coeffs().allFinite() && b.quat.norm() > 1e-9, m, "body '" + b.name + "': bad pos/quat");
    b.quat.normalize();
    require(b.mass >= 0 && std::isfinite(b.mass), m, "body '" + b.name + "': negative mass");
    require(b.joints.empty() || b.mass > 0, m, "body '" + b.name + "' has joints but no mass");
    require((b.inertia.array() >= 0).all() && finiteVec(b.inertia) && finiteVec(b.com), m, "body '" + b.name + "': bad inertia");
    for (JointDesc& j : b.joints) {
      require(!j.name.empty(), m, "a joint of body '" + b.name + "' has no name");
      require(joints.insert(j.name).second, m, "duplicate joint name '" + j.name + "'");
      require(finiteVec(j.axis) && j.axis.norm() > 1e-9, m, "joint '" + j.name + "': zero axis");
      j.axis.normalize();
      require(!j.limited || (std::isfinite(j.range_lo) && std::isfinite(j.range_hi) && j.range_lo <= j.range_hi), m,
              "joint '" + j.name + "': range lo > hi");
      require(j.velocity_limit >= 0 && j.acceleration_limit >= 0 && (!j.torque_limit || *j.torque_limit >= 0), m,
              "joint '" + j.name + "': negative limit");
    }
    for (GeomDesc& g : b.geoms) {
      require(g.role == GeomRole::Visual || !g.name.empty(), m, "a collision geom of body '" + b.name + "' has no name");
      require(g.name.empty() || geoms.insert(g.name).second, m, "duplicate geom name '" + g.name + "'");
      require((g.size.array() >= 0).all() && finiteVec(g.size), m, "geom '" + g.name + "': negative size");
      if (g.fromto) {
        require(g.type == GeomType::Capsule || g.type == GeomType::Cylinder, m, "geom '" + g.name + "': fromto needs a capsule or cylinder");
        require(((*g.fromto)[1] - (*g.fromto)[0]).norm() > 1e-9, m, "geom '" + g.name + "': zero-length fromto");
      }
      g.quat.normalize();
    }
    for (SiteDesc& s : b.sites) {
      require(!s.name.empty() && sites.insert(s.name).second, m, "missing or duplicate site name '" + s.name + "'");
      s.quat.normalize();
    }
    for (CameraDesc& c : b.cameras) {
      require(!c.name.empty() && cameras.insert(c.name).second, m, "missing or duplicate camera name '" + c.name + "'");
      require(c.fovy_deg > 0 && c.fovy_deg < 180, m, "camera '" + c.name + "': fovy outside (0, 180) deg");
      c.quat.normalize();
    }
    for (int ji = 0; ji < static_cast<int>(b.joints.size()); ++ji) joints_.push_back({static_cast<int>(bi), ji});
  }
  for (const ContactExclude& e : spec_.excludes)
    require(bodies.count(e.body1) && bodies.count(e.body2) && e.body1 != e.body2, m,
            "contact exclude names an unknown body: '" + e.body1 + "', '" + e.body2 + "'");
}

int ModelDescription::bodyIndex(const std::string& name) const {
  for (size_t i = 0; i < spec_.bodies.size(); ++i)
    if (spec_.bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

const JointDesc& ModelDescription::joint(const JointRef& r) const {
  return spec_.bodies.at(static_cast<size_t>(r.body)).joints.at(static_cast<size_t>(r.index));
}

int ModelDescription::jointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joint(joints_[i]).name == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> ModelDescription::jointNames() const {
  std::vector<std::string> names;
  for (const JointRef& r : joints_) names.push_back(joint(r).name);
  return names;
}

ModelDescription ModelDescription::withExcludes(std::vector<ContactExclude> excludes) const {
  ModelSpec s = spec_;
  s.excludes = std::move(excludes);
  return ModelDescription(std::move(s));
}

ModelDescription ModelDescription::withJoints(const std::vector<JointDesc>& joints_in_qpos_order) const {
  if (joints_in_qpos_order.size() != joints_.size())
    throw std::invalid_argument("withJoints: " + std::to_string(joints_in_qpos_order.size()) + " joints given, model '" +
                                spec_.name + "' has " + std::to_string(joints_.size()));
  ModelSpec s = spec_;
  for (size_t i = 0; i < joints_.size(); ++i)
    s.bodies[static_cast<size_t>(joints_[i].body)].joints[static_cast<size_t>(joints_[i].index)] = joints_in_qpos_order[i];
  return ModelDescription(std::move(s));
}

double ModelDescription::totalMass() const {
  double m = 0;
  for (const BodyDesc& b : spec_.bodies) m += b.mass;
  return m;
}

}  // namespace mmmsim::models
