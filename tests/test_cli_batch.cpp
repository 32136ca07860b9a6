// mmmsim batch check end to end over a generated database of 200 motions (185 perturbed
// scenarios, the shared real captures, 12 malformed files; scripts/batch_database.py, fixed seed):
// every item has one result line; a sample of items equals single `mmmsim check` runs (exit code,
// counts per code, frames, the error message); kill -9 half way and rerun gives the same
// summary with no item done twice and no partial file; shards merged equal one process.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_runner.hpp"
#include "mmmsim/core/atomic_file.hpp"

namespace fs = std::filesystem;
using json = nlohmann::json;
using mmmsim::readWholeFile;
using mmmsim::test::TempDir;

namespace {

const std::string kCli = MMMSIM_CLI;

/// The database, generated once for all tests of this program.
const fs::path& database() {
  static TempDir* dir = [] {
    auto* d = new TempDir("mmmsim_batch_db");  // lives for the whole program
    const std::string cmd = "python3 " MMMSIM_SOURCE_DIR "/scripts/batch_database.py " + (d->path / "db").string() + " --shared " MMMSIM_SHARED_DIR;
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("cannot generate the database: " + cmd);
    return d;
  }();
  static const fs::path db = dir->path / "db";
  return db;
}

std::vector<json> lines(const fs::path& file) {
  std::vector<json> out;
  std::ifstream in(file);
  for (std::string l; std::getline(in, l);) out.push_back(json::parse(l));
  return out;
}

std::map<std::string, json> byInput(const std::vector<json>& ls) {
  std::map<std::string, json> m;
  for (const json& l : ls) m[l["input"].get<std::string>()] = l;
  return m;
}

/// The summary without its timing figures: what must not depend on how the batch was run.
json results(const fs::path& out) {
  json s = json::parse(readWholeFile(out / "summary.json"));
  s.erase("timing");
  return s;
}

std::vector<fs::path> partialFiles(const fs::path& out) {
  std::vector<fs::path> found;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path());
  return found;
}

int countLines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

}  // namespace

TEST(CliBatch, EveryItemHasOneLineAndMalformedItemsAreErrors) {
  TempDir d;
  const auto r = mmmsim::test::runCli("batch check --dir " + database().string() + " --out " + d.file("out") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto ls = lines(d.path / "out" / "results-0-of-1.jsonl");
  ASSERT_EQ(ls.size(), 200u);
  const auto items = byInput(ls);
  ASSERT_EQ(items.size(), 200u);
  int errors = 0, pass = 0, fail = 0;
  for (const auto& [input, l] : items) {
    if (input.rfind("bad_", 0) == 0) {
      EXPECT_EQ(l["verdict"], "error") << input;
      EXPECT_EQ(l["exit_status"], 2) << input;
      EXPECT_NE(l["error"].get<std::string>().find(input), std::string::npos) << "the message names the file: " << l.dump();
    }
    errors += l["verdict"] == "error";
    pass += l["verdict"] == "pass";
    fail += l["verdict"] == "fail";
    if (l["verdict"] != "error") {
      EXPECT_TRUE(fs::exists(d.path / "out" / l["outputs"]["report"].get<std::string>())) << input;
      EXPECT_EQ(l["content_hash"].get<std::string>().size(), 8u + 16u);
    }
  }
  EXPECT_EQ(errors, 12);  // exactly the malformed ones: the perturbed scenarios and real captures all read
  EXPECT_GT(pass, 10);
  EXPECT_GT(fail, 10);
  const json s = results(d.path / "out");
  EXPECT_EQ(s["items"], 200);
  EXPECT_EQ(s["verdicts"]["error"], 12);
  EXPECT_FALSE(s["heatmap"]["rows"].empty());
  EXPECT_NE(readWholeFile(d.path / "out" / "summary.html").find("Joint × reason"), std::string::npos);
  EXPECT_NE(r.err.find("batch check 0-of-1: 100% (200/200)"), std::string::npos) << "plain progress lines when not a terminal: " << r.err;

  // A sample against single `mmmsim check` processes (two at a time): every malformed item and
  // real capture, and every 20th scenario. (All 200: bench/bench_batch.sh compares them too.)
  std::vector<std::string> sample;
  int k = 0;
  for (const auto& [input, l] : items)
    if (input.rfind("bad_", 0) == 0 || input.rfind("real_", 0) == 0 || k++ % 20 == 0) sample.push_back(input);
  std::string script;
  for (size_t i = 0; i < sample.size(); ++i) {
    const std::string base = d.file("single_" + std::to_string(i));
    script += "'" + kCli + "' check '" + (database() / sample[i]).string() + "' --report " + base + ".json >/dev/null 2>" + base + ".err; echo $? >" + base + ".rc\n";
  }
  std::ofstream(d.path / "singles.txt") << script;
  ASSERT_EQ(std::system(("tr '\\n' '\\0' <" + d.file("singles.txt") + " | xargs -0 -P 2 -n 1 sh -c").c_str()), 0);
  for (size_t i = 0; i < sample.size(); ++i) {
    const std::string base = d.file("single_" + std::to_string(i));
    const json& l = items.at(sample[i]);
    const int rc = std::stoi(readWholeFile(base + ".rc"));
    EXPECT_EQ(rc, l["exit_status"].get<int>()) << sample[i];
    if (rc == 2) {
      const std::string err = readWholeFile(base + ".err");
      EXPECT_NE(err.find("mmmsim: " + l["error"].get<std::string>() + "\n"), std::string::npos) << err << " vs " << l.dump();
      continue;
    }
    const json report = json::parse(readWholeFile(base + ".json"));
    json counts = json::object();
    for (const auto& [code, n] : report["summary"].items())
      if (n.get<int>() > 0) counts[code] = n;
    EXPECT_EQ(counts, l["counts"]) << sample[i];
    EXPECT_EQ(report["frames"], l["frames"]) << sample[i];
    EXPECT_EQ(report["verdict"], l["verdict"]) << sample[i];
    // The batch's per-item report is the single command's report (the motion path aside).
    json batch_report = json::parse(readWholeFile(fs::path(d.file("out")) / l["outputs"]["report"].get<std::string>()));
    EXPECT_EQ(batch_report["violations"], report["violations"]) << sample[i];
  }
}

TEST(CliBatch, KilledHalfWayThenRerunGivesTheSameSummaryAndNoItemTwice) {
  TempDir d;
  const std::string db = database().string(), full = d.file("full"), killed = d.file("killed");
  ASSERT_EQ(mmmsim::test::runCli("batch check --dir " + db + " --out " + full + " --jobs 2 --progress none").exit_code, 0);

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execl(kCli.c_str(), kCli.c_str(), "batch", "check", "--dir", db.c_str(), "--out", killed.c_str(), "--jobs", "2", "--progress", "none",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path results_file = fs::path(killed) / "results-0-of-1.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (countLines(results_file) < 80 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it was killed; the test needs a slower item mix";
  // Complete lines before the rerun (a fragment the kill may have cut is not one).
  int complete = 0;
  {
    const std::string text = readWholeFile(results_file);
    complete = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  }
  ASSERT_LT(complete, 200);

  const auto r = mmmsim::test::runCli("batch check --dir " + db + " --out " + killed + " --jobs 2 --progress none");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(std::to_string(200 - complete) + " run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::to_string(complete) + " already done"), std::string::npos) << r.out;
  const auto ls = lines(results_file);  // every line parses: no fragment left
  EXPECT_EQ(ls.size(), 200u) << "an item was done twice or not at all";
  EXPECT_EQ(byInput(ls).size(), 200u);
  EXPECT_TRUE(partialFiles(killed).empty()) << partialFiles(killed).front();
  for (const json& l : ls)
    if (l.contains("outputs")) {
      EXPECT_NO_THROW(json::parse(readWholeFile(fs::path(killed) / l["outputs"]["report"].get<std::string>()))) << l["input"];
    }
  EXPECT_EQ(results(killed), results(full));
}

TEST(CliBatch, ShardsMergedEqualOneProcess) {
  TempDir d;
  // The first 60 items of the database, listed (relative to the list's folder).
  std::string list = "# a part of the database\n";
  int n = 0;
  for (const auto& e : fs::directory_iterator(database())) {
    if (n++ == 60) break;
    list += "db/" + e.path().filename().string() + "\n";
  }
  fs::copy(database(), d.path / "db", fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  std::ofstream(d.path / "list.txt") << list;
  const std::string common = "batch check --list " + d.file("list.txt") + " --progress none --out ";
  ASSERT_EQ(mmmsim::test::runCli(common + d.file("one")).exit_code, 0);
  std::map<std::string, int> shard_of;
  for (int i = 0; i < 3; ++i) {
    const auto r = mmmsim::test::runCli(common + d.file("sharded") + " --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_FALSE(fs::exists(d.path / "sharded" / "summary.json")) << "a shard of several does not merge";
    for (const json& l : lines(d.path / "sharded" / ("results-" + std::to_string(i) + "-of-3.jsonl")))
      EXPECT_TRUE(shard_of.emplace(l["input"], i).second) << l["input"] << " in two shards";
  }
  EXPECT_EQ(shard_of.size(), 60u);
  const auto m = mmmsim::test::runCli("batch merge " + d.file("sharded"));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("60 items"), std::string::npos) << m.out;
  EXPECT_EQ(results(d.path / "sharded"), results(d.path / "one"));
  EXPECT_EQ(mmmsim::test::runCli("batch check --out " + d.file("x")).exit_code, 2);  // neither --list nor --dir
  EXPECT_EQ(mmmsim::test::runCli(common + d.file("x") + " --shard 3/3").exit_code, 2);
  EXPECT_EQ(mmmsim::test::runCli("batch merge " + d.file("nothing_here")).exit_code, 2);
}

TEST(CliBatch, ConvertScoreAndAdaptGiveWhatTheSingleCommandsGive) {
  TempDir d;
  const fs::path db = d.path / "db";
  fs::create_directories(db);
  for (const char* name : {"real_cmu_131_01.bvh", "real_threejs_pirouette.bvh", "bad_garbage.bvh"})
    fs::copy(database() / name, db / name, fs::copy_options::copy_symlinks);
  const auto c = mmmsim::test::runCli("batch convert --from bvh --to mmm --dir " + db.string() + " --out " + d.file("cv") + " --progress none");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto converted = byInput(lines(d.path / "cv" / "results-0-of-1.jsonl"));
  ASSERT_EQ(converted.size(), 3u);
  EXPECT_EQ(converted.at("bad_garbage.bvh")["verdict"], "error");
  fs::create_directories(d.path / "mmm");
  for (const char* name : {"real_cmu_131_01.bvh", "real_threejs_pirouette.bvh"}) {
    const json& l = converted.at(name);
    ASSERT_EQ(l["verdict"], "ok") << l.dump();
    const std::string single = d.file(std::string(name) + ".txt");
    ASSERT_EQ(mmmsim::test::runCli("convert --from bvh --to mmm " + (db / name).string() + " " + single).exit_code, 0);
    const fs::path batch_out = d.path / "cv" / l["outputs"]["output"].get<std::string>();
    EXPECT_EQ(readWholeFile(batch_out), readWholeFile(single)) << name;
    fs::copy(batch_out, d.path / "mmm" / (std::string(name) + ".txt"));
  }
  // score over the converted MMM motions, against `score --json`
  ASSERT_EQ(mmmsim::test::runCli("batch score --dir " + d.file("mmm") + " --out " + d.file("sc") + " --progress none").exit_code, 0);
  for (const json& l : lines(d.path / "sc" / "results-0-of-1.jsonl")) {
    ASSERT_EQ(l["verdict"], "ok") << l.dump();
    const auto single = mmmsim::test::runCli("score --json " + (d.path / "mmm" / l["input"].get<std::string>()).string());
    json a = json::parse(single.out), b = json::parse(readWholeFile(d.path / "sc" / l["outputs"]["report"].get<std::string>()));
    a.erase("motion");
    b.erase("motion");
    EXPECT_EQ(a, b) << l["input"];
  }
  // adapt of a scenario that passes, against `adapt --out`
  fs::create_directories(d.path / "ad_in");
  fs::copy(fs::path(MMMSIM_SOURCE_DIR) / "scenarios" / "data" / "bow.json", d.path / "ad_in" / "bow.json");
  ASSERT_EQ(mmmsim::test::runCli("batch adapt --dir " + d.file("ad_in") + " --out " + d.file("ad") + " --progress none").exit_code, 0);
  const auto adapted = lines(d.path / "ad" / "results-0-of-1.jsonl");
  ASSERT_EQ(adapted.size(), 1u);
  ASSERT_EQ(adapted[0]["verdict"], "pass") << adapted[0].dump();
  ASSERT_EQ(mmmsim::test::runCli("adapt " + (d.path / "ad_in" / "bow.json").string() + " --out " + d.file("bow.txt")).exit_code, 0);
  EXPECT_EQ(readWholeFile(d.path / "ad" / adapted[0]["outputs"]["output"].get<std::string>()), readWholeFile(d.file("bow.txt")));
}

// Other exporters' skeletons in a database: a Hips-named BVH (the CMU walk renamed to CMU's
// MotionBuilder-friendly names) is converted with the detected "hips" mapping; one whose forearms
// no mapping knows is that item's error, naming the joints.
TEST(CliBatch, BvhSkeletonsAreDetectedAndAnUnmappableOneIsAnItemErrorNamingItsJoints) {
  TempDir d;
  const fs::path db = d.path / "db";
  fs::create_directories(db);
  std::string cmu = readWholeFile(database() / "real_cmu_131_01.bvh");
  const auto rename = [](std::string text, const std::vector<std::pair<std::string, std::string>>& names) {
    for (const auto& [from, to] : names)  // the whole name: followed by the line end (CR LF here)
      for (size_t at = text.find("JOINT " + from); at != std::string::npos; at = text.find("JOINT " + from, at + 1))
        if (const char next = text[at + 6 + from.size()]; next == '\r' || next == '\n') text.replace(at + 6, from.size(), to);
    return text;
  };
  // Parents before children, so that no new name is renamed again.
  std::ofstream(db / "hips_walk.bvh") << rename(cmu, {{"LeftHip", "LeftUpLeg"}, {"RightHip", "RightUpLeg"}, {"LeftKnee", "LeftLeg"},
                                                      {"RightKnee", "RightLeg"}, {"LeftAnkle", "LeftFoot"}, {"RightAnkle", "RightFoot"},
                                                      {"lowerback", "LowerBack"}, {"Chest", "Spine"}, {"Chest2", "Spine1"},
                                                      {"Neck", "Neck1"}, {"lowerneck", "Neck"}, {"LeftShoulder", "LeftArm"},
                                                      {"RightShoulder", "RightArm"}, {"LeftCollar", "LeftShoulder"},
                                                      {"RightCollar", "RightShoulder"}, {"LeftElbow", "LeftForeArm"},
                                                      {"RightElbow", "RightForeArm"}, {"LeftWrist", "LeftHand"},
                                                      {"RightWrist", "RightHand"}, {"LFingers", "LeftHandIndex1"},
                                                      {"RFingers", "RightHandIndex1"}});
  std::ofstream(db / "lower_arm.bvh") << rename(cmu, {{"LeftElbow", "LeftLowerArm"}, {"RightElbow", "RightLowerArm"}});
  const auto r = mmmsim::test::runCli("batch convert --from bvh --to mmm --dir " + db.string() + " --out " + d.file("cv") + " --progress none");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto items = byInput(lines(d.path / "cv" / "results-0-of-1.jsonl"));
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items.at("hips_walk.bvh")["verdict"], "ok") << items.at("hips_walk.bvh").dump();
  const json& bad = items.at("lower_arm.bvh");
  EXPECT_EQ(bad["verdict"], "error");
  EXPECT_NE(bad["error"].get<std::string>().find("the nearest, 'cmu', needs LeftElbow, RightElbow"), std::string::npos) << bad.dump();
  // The detected mapping's conversion equals the single command's.
  const std::string single = d.file("single.txt");
  const auto s = mmmsim::test::runCli("convert --from bvh --to mmm " + (db / "hips_walk.bvh").string() + " " + single);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.err.find("BVH skeleton mapping 'hips'"), std::string::npos) << s.err;
  EXPECT_EQ(readWholeFile(d.path / "cv" / items.at("hips_walk.bvh")["outputs"]["output"].get<std::string>()), readWholeFile(single));
}
