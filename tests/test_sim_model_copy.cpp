// sim::ModelCopy, the one owner of tuned model copies above sim/: the copy is independent of its
// source, tuning runs before the data is made, and every user frees the copy when it throws
// half-way (run under ASan/LeakSanitizer by `MMMSIM_SANITIZE=1 scripts/test.sh`).
#include <gtest/gtest.h>

#include <stdexcept>

#include "frame_solver.hpp"
#include "mmmsim/converters/adapt/constrained_retarget.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/validate/collision_probe.hpp"
#include "mmmsim/validate/robot.hpp"

using namespace mmmsim;

namespace {
const sim::Model& hmc() {
  static const sim::Model m = sim::Model::fromDescription(models::buildHmc());
  return m;
}
}  // namespace

TEST(ModelCopy, IsIndependentAndTunedBeforeItsDataIsMade) {
  const sim::Model& source = hmc();
  sim::ModelCopy copy(source, [](mjModel& m) {
    m.nstack = 1 << 14;
    for (int g = 0; g < m.ngeom; ++g) m.geom_margin[g] = 0.25;
  });
  EXPECT_EQ(copy.model()->nstack, 1 << 14);
  EXPECT_EQ(copy.data()->nstack, 1 << 14) << "the data was made after the tuning";
  EXPECT_NE(source->geom_margin[0], 0.25) << "the source is not changed";
  for (int i = 0; i < copy.model()->nq; ++i) EXPECT_EQ(copy.data()->qpos[i], copy.model()->qpos0[i]);
  sim::ModelCopy moved = std::move(copy);
  EXPECT_EQ(moved.model()->geom_margin[0], 0.25);
}

TEST(ModelCopy, AThrowingTuneLeaksNothing) {
  EXPECT_THROW(sim::ModelCopy(hmc(), [](mjModel&) { throw std::runtime_error("tune failed"); }), std::runtime_error);
}

TEST(ModelCopy, CollisionProbeThrowingAfterTheCopyLeaksNothing) {
  const auto robot = validate::armar3Robot();
  std::vector<validate::JointBinding> joints(1);
  joints[0].name = "nowhere";
  joints[0].qpos_adr = 10000;  // not a qpos address: the probe throws after making its copy
  EXPECT_THROW(validate::CollisionProbe(*robot->model.get(), joints, 0.0), std::invalid_argument);
}

TEST(ModelCopy, FrameSolverThrowingAfterTheCopyLeaksNothing) {
  // The LM solver wants the MMM's 52 DoF; the HMC model has 14: it throws once the copy is made.
  EXPECT_THROW(markerfit::detail::FrameSolver(hmc(), {0}, {1.0}, 0.1, markerfit::Solver::Lm), std::invalid_argument);
}

TEST(ModelCopy, ConstrainedRetargetThrowingAfterTheCopyLeaksNothing) {
  const auto robot = validate::armar3Robot();
  adapt::RetargetSetup setup;
  setup.model = &robot->model;
  setup.qpos_adr = {0};
  setup.lower = Eigen::VectorXd::Constant(1, -1.0);
  setup.upper = Eigen::VectorXd::Constant(1, 1.0);
  setup.segments = {{"nothing", 100000, 1.0}};  // no such body
  EXPECT_THROW(adapt::ConstrainedRetarget(setup, {}), std::invalid_argument);
}
