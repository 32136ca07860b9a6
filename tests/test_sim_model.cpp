// sim::Model / sim::Data: compiling descriptions and MJCF text through MuJoCo's VFS.
#include <gtest/gtest.h>

#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;

TEST(SimModel, TheThreeModelsCompileWithoutWarningsAndHaveTheirDof) {
  const sim::Model mmm = sim::Model::fromDescription(models::buildMmm());
  const sim::Model armar = sim::Model::fromDescription(models::buildArmar3());
  const sim::Model hmc = sim::Model::fromDescription(models::buildHmc());
  EXPECT_EQ(mmm.nq(), 52);
  EXPECT_EQ(armar.nq(), 27);
  EXPECT_EQ(hmc.nq(), 14);
  EXPECT_EQ(mmm.warning(), "");
  EXPECT_EQ(armar.warning(), "");
  EXPECT_EQ(hmc.warning(), "");
}

TEST(SimModel, MuJoCoErrorsBecomeInputErrorsWithTheMessage) {
  try {
    sim::Model::fromMjcf("<mujoco><worldbody><body><joint type=\"hinge\"/></body></worldbody></mujoco>", "broken.xml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.xml: MuJoCo: "), std::string::npos) << what;
    EXPECT_NE(what.find("mass"), std::string::npos) << what;  // MuJoCo's own reason
  }
  EXPECT_THROW(sim::Model::fromMjcf("<mujoco><worldbody>", "truncated.xml"), InputError);
  EXPECT_THROW(sim::Model::fromFile("/nonexistent/model.xml"), InputError);
}

TEST(SimModel, NamesResolveAndMissingNamesThrow) {
  const sim::Model armar = sim::Model::fromDescription(models::buildArmar3());
  EXPECT_GE(armar.jointId("Hip_Pitch"), 0);
  EXPECT_GE(armar.siteId("TCP_L"), 0);
  EXPECT_GE(armar.cameraId("EyeLeftCamera"), 0);
  EXPECT_EQ(armar.jointId("Hip Pitch"), -1);
  EXPECT_THROW(armar.requireJoint("nope"), InputError);
  EXPECT_THROW(armar.requireSite("nope"), InputError);
  EXPECT_THROW(armar.requireBody("nope"), InputError);
}

TEST(SimModel, DataOutlivesTheModelHandleAndRunsKinematics) {
  sim::Data data = [] {
    const sim::Model m = sim::Model::fromDescription(models::buildHmc());
    return sim::Data(m);
  }();
  std::vector<double> q(static_cast<size_t>(data.model().nq()), 0.0);
  q[2] = 1.2;  // BTtz [m]
  data.setQpos(q.data(), true);
  const int torso = data.model().requireBody("torso");
  EXPECT_DOUBLE_EQ(data->xpos[3 * torso + 2], 1.2);
}

TEST(SimModel, FromFileLoadsWhatTheWriterWrote) {
  const auto path = std::filesystem::temp_directory_path() / "mmmsim_test_sim_model_hmc.xml";
  models::writeMjcfFile(path, models::buildHmc());
  const sim::Model m = sim::Model::fromFile(path.string());
  EXPECT_EQ(m.nq(), 14);
  EXPECT_EQ(m.warning(), "");
  std::filesystem::remove(path);
}
