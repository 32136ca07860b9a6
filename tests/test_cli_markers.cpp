// `mmmsim markers` end to end on the shared C3D files: JSON keys and values, text output, unseen
// markers as null, subject selection, exit 2 on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "mmmsim/converters/c3d.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;

namespace {
const std::string kDir = MMMSIM_SHARED_DIR "/data/external/c3d/";

fs::path writeTemp(const std::string& name, const std::string& bytes) {
  const fs::path p = fs::temp_directory_path() / ("mmmsim_markers_" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}
}  // namespace

TEST(CliMarkers, JsonOfTheFirstFrame) {
  const auto r = runCli("markers " + kDir + "cmu_01_01.c3d --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["rate_hz"].get<double>(), 120.0);
  EXPECT_EQ(j["first_frame"], 40);
  EXPECT_EQ(j["last_frame"], 2790);
  EXPECT_EQ(j["frame"], 40);
  ASSERT_EQ(j["labels"].size(), 42u);
  EXPECT_EQ(j["labels"][41], "RBAC-1");
  ASSERT_EQ(j["points"].size(), 42u);
  const auto& lbwt = j["points"]["LBWT"];
  ASSERT_TRUE(lbwt.is_array());
  EXPECT_NEAR(lbwt[0].get<double>(), -1071.985, 6e-4);
  EXPECT_NEAR(lbwt[1].get<double>(), 587.951, 6e-4);
  EXPECT_NEAR(lbwt[2].get<double>(), 1037.334, 6e-4);
}

TEST(CliMarkers, UnseenMarkersAreNull) {
  const auto capture = mmmsim::c3d::readC3d(kDir + "cmu_01_01.c3d");
  long frame = -1;
  int point = -1;
  for (long f = 0; f < capture.frameCount() && frame < 0; ++f)
    for (int p = 0; p < capture.pointCount() && frame < 0; ++p)
      if (!capture.sample(f, p).seen()) frame = capture.first_frame + f, point = p;
  ASSERT_GE(frame, 0);
  const std::string label = capture.labels[static_cast<std::size_t>(point)];
  const auto r = runCli("markers " + kDir + "cmu_01_01.c3d --json --frame " + std::to_string(frame));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frame"], frame);
  EXPECT_TRUE(j["points"][label].is_null()) << label << " in frame " << frame;
  const auto t = runCli("markers " + kDir + "cmu_01_01.c3d --frame " + std::to_string(frame));
  ASSERT_EQ(t.exit_code, 0);
  EXPECT_NE(t.out.find(label), std::string::npos);
  EXPECT_NE(t.out.find("not seen"), std::string::npos);
}

TEST(CliMarkers, TextOutputAndOtherEncodings) {
  const auto r = runCli("markers " + kDir + "cmu_01_01.c3d");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("120 Hz, frames 40..2790 (2751 frames), 42 points, Intel float data"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-1071.985     587.951    1037.334"), std::string::npos) << r.out;
  const auto dec = runCli("markers " + kDir + "c3dorg_sample01_Eb015vi.c3d --json");
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  const auto j = nlohmann::json::parse(dec.out);
  EXPECT_EQ(j["labels"].size(), 26u);
  EXPECT_NEAR(j["points"]["RFT2"][2].get<double>(), 88.917, 6e-4);
  EXPECT_DOUBLE_EQ(j["rate_hz"].get<double>(), 50.0);
}

TEST(CliMarkers, SubjectSelectionAndPrefixStripping) {
  const auto r = runCli("markers " + kDir + "ezc3d_Vicon.c3d --json --subject Daphnee");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["labels"].size(), 43u);
  EXPECT_EQ(j["labels"][0], "ASISr");
  EXPECT_TRUE(j["points"].contains("LATH"));
  const auto s = runCli("markers " + kDir + "ezc3d_Vicon.c3d --json --strip-prefixes");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto k = nlohmann::json::parse(s.out);
  EXPECT_NEAR(k["points"]["gauche_ext"][0].get<double>(), 44.163, 6e-4);
  EXPECT_EQ(runCli("markers " + kDir + "ezc3d_Vicon.c3d --subject nobody").exit_code, 2);
  EXPECT_EQ(runCli("markers " + kDir + "ezc3d_Vicon.c3d --subject boite --strip-prefixes").exit_code, 2);
}

TEST(CliMarkers, BadInputExitsTwoWithAClearMessage) {
  const auto range = runCli("markers " + kDir + "cmu_01_01.c3d --frame 39");
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_NE(range.err.find("outside the file's frames 40..2790"), std::string::npos) << range.err;

  std::ifstream in(kDir + "c3dorg_sample01_Eb015pi.c3d", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path truncated = writeTemp("truncated.c3d", bytes.substr(0, 20000));
  const auto t = runCli("markers " + truncated.string());
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find(truncated.string() + ": byte 5120: truncated data section"), std::string::npos) << t.err;
  const fs::path garbage = writeTemp("garbage.c3d", std::string(2000, 'x'));
  const auto g = runCli("markers " + garbage.string());
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_NE(g.err.find("not a C3D file"), std::string::npos) << g.err;
  const auto missing = runCli("markers /nonexistent/none.c3d");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/none.c3d"), std::string::npos);
  EXPECT_EQ(runCli("markers").exit_code, 2);
  fs::remove(truncated);
  fs::remove(garbage);
}
