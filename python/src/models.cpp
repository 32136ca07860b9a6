// mmmsim.models: the model files (models/model_files), the MJCF text of each model and forward
// kinematics of whole motions through MuJoCo (sim::Model, sim::Data, sim::QposMap).
#include <mujoco/mujoco.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <map>
#include <mutex>

#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/model_files.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/sim/qpos_map.hpp"
#include "py_motion.hpp"

namespace mmmsim::python {
namespace {

/// The compiled kinematic model of a layout (the layout's name is the model's), built once per height.
const sim::Model& compiledFor(const std::string& name, double height_m) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, double>, sim::Model> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(name, name == "armar3" ? 0.0 : height_m);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, sim::Model::fromDescription(models::buildModelByName(name, height_m, 70.0, false))).first;
  return it->second;
}

py::tuple forwardKinematics(const py::object& motion, double height_m) {
  const PyMotionPtr in = asMotion(motion, mmmLayout());
  const Motion& mo = in->motion;
  const sim::Model& model = compiledFor(mo.layout->name(), height_m);
  const int bodies = model->nbody - 1;  // without MuJoCo's world body
  py::array_t<double> poses({static_cast<py::ssize_t>(mo.frameCount()), static_cast<py::ssize_t>(bodies), py::ssize_t{4}, py::ssize_t{4}});
  double* T = poses.mutable_data();
  {
    py::gil_scoped_release release;
    const sim::QposMap map(mo.layout, model);
    sim::Data data(model);
    Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(model->qpos0, model.nq());
    for (int f = 0; f < mo.frameCount(); ++f) {
      map.toQpos(mo.frames.row(f).data(), qpos.data());
      data.setQpos(qpos.data());
      for (int b = 0; b < bodies; ++b) {
        const double* R = data->xmat + 9 * (b + 1);  // row-major 3 × 3: R_world_body
        const double* p_m = data->xpos + 3 * (b + 1);
        double* out = T + 16 * (static_cast<size_t>(f) * bodies + b);
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) out[4 * r + c] = R[3 * r + c];
          out[4 * r + 3] = p_m[r];
        }
        out[12] = out[13] = out[14] = 0.0;
        out[15] = 1.0;
      }
    }
  }
  std::vector<std::string> names;
  for (int b = 1; b <= bodies; ++b) {
    const char* name = mj_id2name(model.get(), mjOBJ_BODY, b);
    names.emplace_back(name ? name : "body" + std::to_string(b));
  }
  return py::make_tuple(poses, names);
}

}  // namespace

void bindModels(py::module_& m) {
  py::module_ models = m.def_submodule("models", "the MMM, ARMAR-III and HMC models");
  models.def(
      "write",
      [](const std::filesystem::path& out_dir, double height_m, double mass_kg, double fovy_deg, int samples) {
        models::ModelFilesOptions o;
        o.height_m = height_m;
        o.mass_kg = mass_kg;
        o.fovy_deg = fovy_deg;
        o.samples = samples;
        models::ModelFilesSummary s;
        {
          py::gil_scoped_release release;
          s = models::writeModelFiles(out_dir, o);
        }
        std::vector<std::filesystem::path> files;
        for (const auto& x : s.models) files.push_back(x.xml);
        files.push_back(s.profile);
        return files;
      },
      py::arg("out_dir"), py::kw_only(), py::arg("height_m") = models::ModelFilesOptions{}.height_m,
      py::arg("mass_kg") = models::ModelFilesOptions{}.mass_kg, py::arg("fovy_deg") = models::ModelFilesOptions{}.fovy_deg,
      py::arg("samples") = models::ModelFilesOptions{}.samples);
  models.def(
      "mjcf",
      [](const std::string& name, double height_m, double mass_kg, bool allowed_collisions) {
        py::gil_scoped_release release;
        return models::writeMjcf(models::buildModelByName(name, height_m, mass_kg, allowed_collisions));
      },
      py::arg("name"), py::kw_only(), py::arg("height_m") = kDefaultBodyHeight_m, py::arg("mass_kg") = 70.0,
      py::arg("allowed_collisions") = true);
  models.def("forward_kinematics", &forwardKinematics, py::arg("motion"), py::kw_only(), py::arg("height_m") = kDefaultBodyHeight_m);
}

}  // namespace mmmsim::python
