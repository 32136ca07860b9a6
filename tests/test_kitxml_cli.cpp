// `mmmsim info` on KIT MMM XML: the real KIT-ML motion, and a malformed file → exit 2 with
// file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;

TEST(KitXmlCli, InfoReadsKitml00001) {
  const fs::path file = fs::path(MMMSIM_SHARED_DIR) / "data/external/mmm/kitml_00001_mmm.xml";
  const auto r = runCli("info " + file.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "kit");
  EXPECT_EQ(j["layout"], "mmm");
  EXPECT_EQ(j["frames"], 378);
  EXPECT_NEAR(j["rate_hz"].get<double>(), 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(j["kit"]["height_m"].get<double>(), 1.82);
  EXPECT_DOUBLE_EQ(j["kit"]["mass_kg"].get<double>(), 100.0);
  EXPECT_GE(j["joints"]["RTtx_joint"]["max"].get<double>(), 1142.97);  // the first root x, mm
  // The dropped and the missing joints are reported on stderr.
  EXPECT_NE(r.err.find("LMrot_joint"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("LSCx_joint"), std::string::npos) << r.err;
  // Text output names the format's facts.
  const auto t = runCli("info " + file.string());
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("378 frames"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("KIT MMM XML: height 1.82 m, mass 100 kg"), std::string::npos) << t.out;
}

TEST(KitXmlCli, MalformedKitXmlExitsTwoWithFileAndLine) {
  const fs::path p = fs::temp_directory_path() / ("mmmsim_kitcli_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(p) << "<?xml version='1.0'?>\n<MMM>\n<Motion name='x'>\n<JointOrder><Joint name='Tail_joint'/></JointOrder>\n</Motion>\n</MMM>\n";
  const auto r = runCli("info " + p.string());
  fs::remove(p);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(p.string() + ":4: unknown joint 'Tail_joint'"), std::string::npos) << r.err;
}
