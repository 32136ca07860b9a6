#pragma once
// Poses a model and lists its self-contacts closer than a clearance: the one place that runs
// mj_kinematics + mj_collision for the checker (SelfCollisionCheck, the trajectory generator).
// Owns a private copy of the model tuned by sim::tuneForContactQueries (contacts on, every margin
// raised to the clearance: MuJoCo only reports pairs closer than their margin), and one mjData. Contacts
// with a geom of the world body (floor, scenery) are not self-contacts and are skipped.
// Not thread-safe; one probe per thread.
#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "mmmsim/sim/model.hpp"
#include "mmmsim/validate/trajectory.hpp"

namespace mmmsim::validate {

class CollisionProbe {
 public:
  /// `joints` says where each value of a state goes in qpos; joints of the model that are not
  /// listed stay at qpos0.
  CollisionProbe(const mjModel& model, const std::vector<JointBinding>& joints, double clearance_mm);
  CollisionProbe(const CollisionProbe&) = delete;
  CollisionProbe& operator=(const CollisionProbe&) = delete;

  /// Poses the model at `q` (one value per joint, MuJoCo units), runs mj_kinematics and
  /// mj_collision, and returns the number of close contacts (≥ 0). Throws std::runtime_error when
  /// MuJoCo's contact list overflowed (contacts were lost: the state cannot be cleared).
  int pose(const double* q);

  struct Close {
    int geom_a, geom_b;  ///< geom_a < geom_b
    double dist_m;       ///< signed distance, negative = penetration
  };
  /// The close contacts of the last pose(), in MuJoCo's order (a pair may appear more than once).
  const std::vector<Close>& close() const { return close_; }
  /// The smallest self-contact distance of the last pose() (+∞ when there is none).
  double minDistance() const;
  double clearance_m() const { return clearance_m_; }
  long long states() const { return states_; }
  const mjModel& model() const { return *copy_.model(); }
  const mjData& data() const { return *copy_.data(); }

 private:
  double clearance_m_;
  sim::ModelCopy copy_;
  std::vector<int> qpos_adr_;
  std::vector<Close> close_;
  long long states_ = 0;
};

}  // namespace mmmsim::validate
