#pragma once
// A compiled MuJoCo model (immutable, shareable between threads) and per-run state.
// sim::Model owns an mjModel* compiled from a ModelDescription or an MJCF string (through
// MuJoCo's virtual file system, no temporary files); sim::Data owns an mjData* for one run.
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

/// A private, mutable copy of a compiled model with its own state, for users that tune the model
/// before they use it (geom margins, contact-list and stack sizes, colours, visual settings) or
/// change it while they work (marker fitting moves sites). `tune` runs on the copy before its
/// mjData is made, so sizes it changes take effect. Owns both (freed on every path, exceptions
/// included); movable, not copyable. The source Model is not changed.
class ModelCopy {
 public:
  /// Whether the copy gets its own mjData (a renderer needs only the model).
  enum class WithData { Yes, No };
  explicit ModelCopy(const Model& source, const std::function<void(mjModel&)>& tune = {});
  /// A copy of a raw compiled model (e.g. a scene's), called `name` in messages; without data
  /// when `with_data` is No (data() is then nullptr).
  ModelCopy(const mjModel& source, std::string name, const std::function<void(mjModel&)>& tune = {},
            WithData with_data = WithData::Yes);
  ModelCopy(ModelCopy&&) noexcept = default;
  ModelCopy& operator=(ModelCopy&&) noexcept = default;

  mjModel* model() { return model_.get(); }
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const std::string& name() const { return name_; }

  /// Sets the listed qpos entries (MuJoCo units; the others keep their value) and runs
  /// mj_kinematics.
  void setQposAt(const std::vector<int>& qpos_adr, const double* values);

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::string name_;
};

}  // namespace mmmsim::sim
