// mmmsim models: writes the three models and reports; same arguments → identical bytes.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;
namespace fs = std::filesystem;

TEST(ModelsCommand, WritesLoadableDeterministicModels) {
  const fs::path a = fs::temp_directory_path() / "mmmsim_test_models_a", b = fs::temp_directory_path() / "mmmsim_test_models_b";
  fs::remove_all(a);
  fs::remove_all(b);
  const test::CliResult r1 = test::runCli("models --out " + a.string() + " --height 1.8 --mass 75");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const test::CliResult r2 = test::runCli("models --out " + b.string() + " --height 1.8 --mass 75");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  for (const char* f : {"mmm.xml", "armar3.xml", "hmc.xml", "mmm_collisions.txt", "armar3_collisions.json",
                        "hmc_collisions.txt", "armar3_profile.json"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_EQ(readWholeFile(a / f), readWholeFile(b / f)) << f;
  }
  const std::pair<const char*, int> expected[] = {{"mmm.xml", 52}, {"armar3.xml", 27}, {"hmc.xml", 14}};
  for (const auto& [f, nq] : expected) {
    const sim::Model m = sim::Model::fromFile((a / f).string());
    EXPECT_EQ(m.nq(), nq) << f;
    EXPECT_EQ(m.warning(), "") << f;
  }
  EXPECT_NE(readWholeFile(a / "mmm.xml").find("H = 1.8 m"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(ModelsCommand, BadArgumentsExitWith2) {
  EXPECT_EQ(test::runCli("models --out /tmp/mmmsim_x --height 0.1").exit_code, 2);
  EXPECT_EQ(test::runCli("models").exit_code, 2);
}
