// mmmsim recognize: train from a labelled directory, recognise, evaluate, online mode, and bad
// input (unknown model version, empty motion, wrong layout, bad labels) → exit 2, clear message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using mmmsim::test::runCli;
using mmmsim::test::TempDir;
namespace fs = std::filesystem;

const std::string kActions = " --actions " MMMSIM_SOURCE_DIR "/scenarios/data --actions " MMMSIM_SOURCE_DIR "/scenarios/actions";

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(CliRecognize, TrainsFromALabelledDirectoryRecognisesAndEvaluates) {
  TempDir tmp("mmmsim_cli_recognize");
  ASSERT_EQ(runCli("recognize generate --out " + tmp / "lib" + " --seed 3 --per-class 3" + kActions).exit_code, 0);
  ASSERT_TRUE(fs::exists(tmp / "lib/labels.json"));
  ASSERT_TRUE(fs::exists(tmp / "lib/wave_002.txt"));
  for (const char* method : {"dtw", "dba"}) {
    const std::string model = tmp / (std::string(method) + ".json");
    const auto t = runCli("recognize train " + tmp / "lib" + " --out " + model + " --method " + method);
    ASSERT_EQ(t.exit_code, 0) << t.err;
    EXPECT_EQ(nlohmann::json::parse(std::ifstream(model))["version"], 1);
    const auto r = runCli("recognize " + tmp / "lib/bow_001.txt" + " --model " + model + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["class"], "bow");
    EXPECT_LT(j["score"].get<double>(), j["runner_up_score"].get<double>());
  }
  const auto text = runCli("recognize " + tmp / "lib/clap_000.txt" + " --model " + tmp / "dtw.json");
  EXPECT_EQ(text.out.rfind("clap  score ", 0), 0u) << text.out;
  EXPECT_NE(text.out.find("runner-up"), std::string::npos);
  const auto e = runCli("recognize eval " + tmp / "lib" + " --model " + tmp / "dba.json" + " --png " + tmp / "cm.png" + " --html " +
                        tmp / "r.html" + " --json " + tmp / "r.json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_GT(fs::file_size(tmp / "cm.png"), 1000u);
  const auto report = nlohmann::json::parse(std::ifstream(tmp / "r.json"));
  EXPECT_EQ(report["motions"], 33);
  EXPECT_EQ(report["confusion"].size(), 11u);
  std::ifstream html(tmp / "r.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("data:image/png;base64,"), std::string::npos);
  // Online mode over one motion: one interval with its class.
  const auto online = runCli("recognize " + tmp / "lib/wave_001.txt" + " --model " + tmp / "dtw.json" + " --online --json");
  ASSERT_EQ(online.exit_code, 0) << online.err;
  const auto segments = nlohmann::json::parse(online.out);
  ASSERT_GE(segments.size(), 1u);
  EXPECT_EQ(segments[0]["class"], "wave");
}

TEST(CliRecognize, BadInputExitsWithTwoAndSaysWhy) {
  TempDir tmp("mmmsim_cli_recognize_bad");
  ASSERT_EQ(runCli("recognize generate --out " + tmp / "lib" + " --seed 4 --per-class 1" + kActions).exit_code, 0);
  ASSERT_EQ(runCli("recognize train " + tmp / "lib" + " --out " + tmp / "m.json --method dba").exit_code, 0);
  const std::string motion = tmp / "lib/wave_000.txt";

  auto model = nlohmann::json::parse(std::ifstream(tmp / "m.json"));
  model["version"] = 7;
  write(tmp / "v7.json", model.dump());
  auto r = runCli("recognize " + motion + " --model " + tmp / "v7.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unsupported recognition model version 7"), std::string::npos) << r.err;

  write(tmp / "empty.txt", "");
  r = runCli("recognize " + tmp / "empty.txt" + " --model " + tmp / "m.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("empty.txt"), std::string::npos) << r.err;

  std::string frame;
  for (int i = 0; i < 52; ++i) frame += "0 ";
  write(tmp / "one.txt", frame + "0\n");
  r = runCli("recognize " + tmp / "one.txt" + " --model " + tmp / "m.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("at least 2"), std::string::npos) << r.err;

  // An HMC motion (15 numbers a frame) read as the MMM: the reader says how the numbers do not fit.
  std::string hmc;
  for (int f = 0; f < 3; ++f) {
    for (int i = 0; i < 14; ++i) hmc += "0 ";
    hmc += std::to_string(10 * f) + "\n";
  }
  write(tmp / "hmc.txt", hmc);
  r = runCli("recognize " + tmp / "hmc.txt" + " --model " + tmp / "m.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("hmc.txt"), std::string::npos) << r.err;
  // … and with --layout hmc it is the tracker's output, recognised through f1.
  r = runCli("recognize " + tmp / "hmc.txt" + " --model " + tmp / "m.json --layout hmc --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = runCli("recognize " + tmp / "hmc.txt" + " --model " + tmp / "m.json --layout armar3");
  EXPECT_EQ(r.exit_code, 2);

  write(tmp / "notjson.json", "{");
  r = runCli("recognize " + motion + " --model " + tmp / "notjson.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not valid JSON"), std::string::npos) << r.err;

  fs::create_directories(tmp / "nolabels");
  r = runCli("recognize train " + tmp / "nolabels" + " --out " + tmp / "x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("labels.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "x.json"));
  r = runCli("recognize train " + tmp / "lib" + " --out " + tmp / "x.json --joints arms,tail");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown joint group 'tail'"), std::string::npos) << r.err;
  write(tmp / "lib/labels.json", R"({"wave_000.txt": 3})");
  r = runCli("recognize train " + tmp / "lib" + " --out " + tmp / "x.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("must be a non-empty string"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "x.json"));
  r = runCli("recognize");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
