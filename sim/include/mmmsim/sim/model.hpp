#pragma once
// A compiled MuJoCo model (immutable, shareable between threads) and per-run state.
// sim::Model owns an mjModel* compiled from a ModelDescription or an MJCF string (through
// MuJoCo's virtual file system, no temporary files); sim::Data owns an mjData* for one run.
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "mmmsim/models/model_description.hpp"

namespace mmmsim::sim {

class Model {
 public:
  /// Compiles MJCF text. Throws InputError("<source_name>: MuJoCo: <message>") when MuJoCo
  /// rejects it; a compiler warning is kept in warning().
  static Model fromMjcf(const std::string& mjcf_text, const std::string& source_name = "model.xml");
  /// Writes the description with the one MJCF writer and compiles it.
  static Model fromDescription(const models::ModelDescription& description);
  /// Reads and compiles an MJCF file (through mj_loadXML with its real path, so relative
  /// asset paths work).
  static Model fromFile(const std::string& path);

  const mjModel* get() const { return model_.get(); }
  const mjModel* operator->() const { return model_.get(); }
  int nq() const { return model_->nq; }
  int nv() const { return model_->nv; }
  /// MuJoCo's warning text from loading (empty if none).
  const std::string& warning() const { return warning_; }
  const std::string& name() const { return name_; }

  /// id of a named object or −1 (mj_name2id).
  int jointId(const std::string& name) const;
  int bodyId(const std::string& name) const;
  int siteId(const std::string& name) const;
  int geomId(const std::string& name) const;
  int cameraId(const std::string& name) const;
  /// Like jointId, but throws InputError naming the model when missing.
  int requireJoint(const std::string& name) const;
  int requireSite(const std::string& name) const;
  int requireBody(const std::string& name) const;

 private:
  struct Deleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  Model(mjModel* m, std::string warning, std::string name);
  std::shared_ptr<const mjModel> model_;
  std::string warning_;
  std::string name_;
};

/// Per-run state of one Model (mjData); keeps the Model alive. Movable, not copyable.
class Data {
 public:
  explicit Data(const Model& model);
  Data(Data&&) noexcept = default;
  Data& operator=(Data&&) noexcept = default;

  mjData* get() { return data_.get(); }
  const mjData* get() const { return data_.get(); }
  mjData* operator->() { return data_.get(); }
  const Model& model() const { return model_; }

  /// Sets qpos (size nq, MuJoCo units), zeroes qvel and runs kinematics() (+ mj_collision if asked).
  void setQpos(const double* qpos, bool collide = false);
  /// mj_kinematics, mj_comPos and mj_camlight: body, geom, site and camera poses for the current qpos.
  void kinematics();

 private:
  struct Deleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  Model model_;  // a copy shares ownership of the compiled mjModel
  std::unique_ptr<mjData, Deleter> data_;
};

}  // namespace mmmsim::sim
