#pragma once
// One description type for any kinematic model (MMM, ARMAR-III, HMC, ...): a tree of bodies with
// joints, geoms, sites, cameras and inertial data, plus explicit contact excludes. It is built
// once from a plain `ModelSpec` and is immutable afterwards (like MuJoCo's mjModel); the MJCF
// writer, the pure-Eigen forward kinematics and sim::Model all read it.
//
// Units: metres, radians, kilograms, seconds (MuJoCo's). Every position/orientation is given in
// the frame of the owning body; a body's pos/quat are relative to its parent body (or the world).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mmmsim::models {

enum class JointType { Hinge, Slide };

/// One single-DoF joint. Several joints in one body compose in the order listed (MuJoCo's rule),
/// so an X'Z'Y' ball is three hinges x, z, y in one body.
struct JointDesc {
  std::string name;                                ///< MJCF joint name (unique in the model)
  JointType type = JointType::Hinge;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< unit vector in the body frame
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();   ///< anchor in the body frame [m]
  bool limited = true;
  double range_lo = 0.0, range_hi = 0.0;           ///< [rad] hinge, [m] slide; only if limited
  double velocity_limit = 0.0;                     ///< [rad/s] or [m/s]; 0 = none given
  double acceleration_limit = 0.0;                 ///< [rad/s²] or [m/s²]; 0 = none given
  std::optional<double> torque_limit;              ///< [N·m] or [N]; none = unknown
  double damping = 0.0;                            ///< MJCF damping [N·m·s/rad]
  double armature = 0.0;                           ///< MJCF armature [kg·m²]
};

enum class GeomType { Sphere, Capsule, Cylinder, Box, Ellipsoid };

/// Collision geoms take part in contacts (contype/conaffinity as given, MuJoCo group 0);
/// visual geoms never collide (written with contype = conaffinity = 0, group 1).
enum class GeomRole { Collision, Visual };

struct GeomDesc {
  std::string name;  ///< unique in the model (may be empty for visual geoms)
  GeomType type = GeomType::Sphere;
  /// MuJoCo size semantics [m]: sphere (r); capsule/cylinder (r, half-length); box (half-sizes);
  /// ellipsoid (radii). With `fromto`, size[1] of capsules/cylinders is ignored.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();                ///< centre in the body frame [m]
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();     ///< orientation in the body frame
  /// Capsule/cylinder given by its segment ends in the body frame [m] (then pos/quat are unused).
  std::optional<std::array<Eigen::Vector3d, 2>> fromto;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
  GeomRole role = GeomRole::Collision;
  int contype = 1, conaffinity = 1;  ///< collision geoms only
};

/// What a site is for; written as the MuJoCo site group so viewers can toggle them.
enum class SiteKind {
  Marker = 3,   ///< virtual motion-capture marker (KIT, CMU)
  Scoring = 4,  ///< joint centres, hand centres, fingertips, head top (for scoring)
  Tool = 2,     ///< tool centre points and grasp points
  Other = 5,
};

struct SiteDesc {
  std::string name;  ///< unique in the model
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();             ///< in the body frame [m]
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();  ///< in the body frame
  double radius = 0.01;                                      ///< drawn sphere radius [m]
  SiteKind kind = SiteKind::Other;
  Eigen::Vector4d rgba{0.9, 0.2, 0.2, 1.0};
};

/// A MuJoCo camera: it looks along its own −z axis, +y is image up, +x image right.
struct CameraDesc {
  std::string name;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();             ///< in the body frame [m]
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();  ///< camera frame in the body frame
  double fovy_deg = 45.0;                                    ///< vertical field of view [deg]
  int width_px = 640, height_px = 480;  ///< intended image size (not written: MuJoCo 2.2.2 has no such attribute)
};

struct BodyDesc {
  std::string name;  ///< unique in the model
  int parent = -1;   ///< index of the parent body in the description; −1 = the world
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();             ///< in the parent frame [m]
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();  ///< body frame in the parent frame
  std::vector<JointDesc> joints;  ///< empty = welded to the parent
  std::vector<GeomDesc> geoms;
  std::vector<SiteDesc> sites;
  std::vector<CameraDesc> cameras;
  double mass = 0.0;                                     ///< [kg] (> 0 for bodies with joints)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< centre of mass in the body frame [m]
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();     ///< principal moments, axes = body axes [kg·m²]
};

/// A body pair MuJoCo must never test for contact, and why (written as <contact><exclude>).
struct ContactExclude {
  std::string body1, body2;
  std::string reason;  ///< e.g. "adjacent", "zero pose", "colliding in 97.5 % of 1000 samples"
};

/// Plain, mutable input of a ModelDescription. Bodies may be listed in any order in which every
/// parent comes before its children.
struct ModelSpec {
  std::string name;
  std::string comment;  ///< written as an XML comment at the top of the MJCF file
  std::vector<BodyDesc> bodies;
  std::vector<ContactExclude> excludes;
  double timestep_s = 0.002;
  /// MuJoCo 2.2.2 <size nconmax njmax>: room for contacts and constraint rows. 0 = sized to the
  /// model by the MJCF writer (sizedContacts): MuJoCo's stack grows with njmax², and the old fixed
  /// njmax 2000 made every compile clear 160 MB (≈ 180 ms of CPU per model).
  int nconmax = 0;
  int njmax = 0;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

/// Where a joint lives: body index and index in that body's joint list.
struct JointRef {
  int body = -1;
  int index = -1;
};

/// An immutable, validated kinematic model. Bodies are stored in depth-first pre-order (children
/// in the order given), which is MuJoCo's body order: body i here is MuJoCo body id i + 1
/// (0 is the world), and `joints()` lists the joints in MuJoCo's qpos order.
class ModelDescription {
 public:
  /// Validates and reorders; throws std::invalid_argument naming the offending element on
  /// duplicate or empty names, a parent after its child, zero-length axes, lo > hi, a moving body
  /// without positive mass, a negative size, or an exclude naming an unknown body.
  explicit ModelDescription(ModelSpec spec);

  const std::string& name() const { return spec_.name; }
  const ModelSpec& spec() const { return spec_; }
  const std::vector<BodyDesc>& bodies() const { return spec_.bodies; }
  const BodyDesc& body(int i) const { return spec_.bodies.at(static_cast<size_t>(i)); }
  int bodyCount() const { return static_cast<int>(spec_.bodies.size()); }
  /// Index of the body with this name, or −1.
  int bodyIndex(const std::string& name) const;
  const std::vector<ContactExclude>& excludes() const { return spec_.excludes; }

  /// All joints in MuJoCo qpos order (every joint here has one qpos entry).
  const std::vector<JointRef>& joints() const { return joints_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const JointDesc& joint(const JointRef& r) const;
  const JointDesc& joint(int qpos_index) const { return joint(joints_.at(static_cast<size_t>(qpos_index))); }
  /// qpos index of the joint with this MJCF name, or −1.
  int jointIndex(const std::string& name) const;
  /// Names of all joints in qpos order.
  std::vector<std::string> jointNames() const;

  /// A copy with the contact excludes replaced.
  ModelDescription withExcludes(std::vector<ContactExclude> excludes) const;
  /// A copy with per-joint changes (e.g. from a robot profile) applied.
  ModelDescription withJoints(const std::vector<JointDesc>& joints_in_qpos_order) const;

  double totalMass() const;

 private:
  ModelSpec spec_;
  std::vector<JointRef> joints_;
};

using DescriptionPtr = std::shared_ptr<const ModelDescription>;

/// Quaternion helpers used by the builders.
Eigen::Quaterniond quatFromMatrix(const Eigen::Matrix3d& R);

}  // namespace mmmsim::models
