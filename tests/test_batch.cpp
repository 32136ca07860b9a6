// batch/: stable shards independent of listing order, list and folder items, the result log's
// repair of a killed writer's last line, runBatch's resume / isolation / crash rule, summarize().
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <random>
#include <set>

#include "cli_runner.hpp"
#include "mmmsim/batch/items.hpp"
#include "mmmsim/batch/merge.hpp"
#include "mmmsim/batch/result_log.hpp"
#include "mmmsim/batch/runner.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

using namespace mmmsim;
using namespace mmmsim::batch;
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using mmmsim::test::TempDir;

namespace {

std::vector<Item> namedItems(int n, std::mt19937& rng) {
  std::vector<Item> items;
  for (int i = 0; i < n; ++i) {
    const std::string name = "db/sub" + std::to_string(rng() % 7) + "/motion_" + std::to_string(i) + ".bvh";
    items.push_back({name, name, name});
  }
  return items;
}

std::set<std::string> inputsOf(const std::vector<Item>& items) {
  std::set<std::string> s;
  for (const Item& i : items) s.insert(i.input);
  return s;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

BatchOptions options(const fs::path& out) {
  BatchOptions o;
  o.out = out;
  o.command = "test";
  o.options = {{"--margin", "0.1"}};
  o.progress = ProgressBar::Mode::Never;
  return o;
}

}  // namespace

TEST(BatchItems, Fnv1aKnownValues) {
  EXPECT_EQ(stableHash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(stableHash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(stableHash("foobar"), 0x85944171f73967e8ull);
}

TEST(BatchItems, ShardsPartitionTheItemsWhateverTheOrder) {
  std::mt19937 rng(19);
  for (int round = 0; round < 20; ++round) {
    std::vector<Item> items = namedItems(200 + static_cast<int>(rng() % 300), rng);
    const int n = 1 + static_cast<int>(rng() % 8);
    std::vector<Item> shuffled = items;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    std::set<std::string> seen;
    size_t total = 0;
    for (int i = 0; i < n; ++i) {
      const auto a = itemsOfShard(items, {i, n}), b = itemsOfShard(shuffled, {i, n});
      EXPECT_EQ(inputsOf(a), inputsOf(b)) << "shard " << i << "/" << n << " depends on the order";
      // Roughly balanced: FNV-1a spreads paths evenly (within ±50 % of the mean for ≥ 200 items).
      EXPECT_GT(a.size(), items.size() / n / 2);
      EXPECT_LT(a.size(), items.size() * 3 / n / 2 + 1);
      for (const Item& it : a) EXPECT_TRUE(seen.insert(it.input).second) << it.input << " in two shards";
      total += a.size();
    }
    EXPECT_EQ(total, items.size());
  }
}

TEST(BatchItems, ParseShardRejectsNonsense) {
  EXPECT_EQ(parseShard("3/4").index, 3);
  EXPECT_EQ(parseShard("3/4").count, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4x", ""}) EXPECT_THROW(parseShard(bad), UsageError) << bad;
}

TEST(BatchItems, ListAndFolder) {
  TempDir d;
  write(d.path / "db" / "a.json", "1");
  write(d.path / "db" / "x" / "b.bvh", "2");
  write(d.path / "db" / ".hidden", "3");
  write(d.path / "db" / ".git" / "c", "4");
  const auto dir = itemsFromDir(d.path / "db");
  ASSERT_EQ(dir.size(), 2u);
  EXPECT_EQ(dir[0].input, "a.json");
  EXPECT_EQ(dir[1].input, "x/b.bvh");
  EXPECT_NE(dir[0].key, dir[1].key);
  write(d.path / "list.txt", "# motions\ndb/a.json\n\n  db/x/b.bvh  \ndb/a.json\n/abs/c.xml\n");
  const auto list = itemsFromList(d.path / "list.txt");
  ASSERT_EQ(list.size(), 3u);  // the duplicate dropped
  EXPECT_EQ(list[1].input, "db/x/b.bvh");
  EXPECT_EQ(list[1].path, d.path / "db/x/b.bvh");  // relative to the list's folder
  EXPECT_EQ(list[2].path, "/abs/c.xml");
  EXPECT_THROW(itemsFromDir(d.path / "nope"), InputError);
  EXPECT_THROW(itemsFromList(d.path / "nope.txt"), InputError);
  EXPECT_NE(contentHash(d.path / "db" / "a.json"), contentHash(d.path / "db" / "x" / "b.bvh"));
}

TEST(BatchResultLog, CutsAKilledWritersFragmentAndCounts) {
  TempDir d;
  const fs::path p = d.path / "r.jsonl";
  write(p, "{\"input\":\"a\",\"content_hash\":\"h\",\"options_hash\":\"o\"}\n{\"input\":\"b\",\"cont");
  {
    ResultLog log(p);
    EXPECT_EQ(log.count("a", "h", "o"), 1);
    EXPECT_EQ(log.count("b", "h", "o"), 0);
    EXPECT_EQ(log.count("a", "h2", "o"), 0);
    log.append({{"input", "b"}, {"content_hash", "h"}, {"options_hash", "o"}});
    EXPECT_EQ(log.count("b", "h", "o"), 1);
  }
  const auto lines = readResultLines(p);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1]["input"], "b");
  EXPECT_EQ(readWholeFile(p).find("cont\""), std::string::npos) << "the fragment was kept";
}

TEST(BatchRunner, ResumesIsolatesAndNeverRunsAnItemTwice) {
  TempDir d;
  std::vector<Item> items;
  for (int i = 0; i < 40; ++i) {
    // Built by appending: `"m" + std::to_string(i)` trips a false GCC 12 -Wrestrict warning.
    const std::string name = std::string("m").append(std::to_string(i)).append(".txt");
    write(d.path / "db" / name, std::to_string(i));
    items.push_back({name, d.path / "db" / name, std::string("k").append(std::to_string(i))});
  }
  std::atomic<int> calls{0};
  const ItemFunction work = [&](const Item& item) {
    ++calls;
    const int v = std::stoi(readWholeFile(item.path));
    if (v % 10 == 3) throw InputError(item.path.string() + ":1:1: bad number");
    ItemWork w;
    w.exit_status = v % 2;
    w.verdict = v % 2 ? "fail" : "pass";
    w.fields["counts"] = json{{"JUMP", v % 2 ? v : 0}};
    w.files = {{"reports/" + item.key + ".json", std::to_string(v)}};
    return w;
  };
  BatchOptions o = options(d.path / "out");
  o.jobs = 3;
  BatchStats s = runBatch(items, o, work);
  EXPECT_EQ(s.run, 40);
  EXPECT_EQ(s.errors, 4);
  EXPECT_EQ(calls, 40);
  auto lines = readResultLines(resultsPath(o.out, o.shard));
  ASSERT_EQ(lines.size(), 40u);
  for (const json& l : lines) {
    const int v = std::stoi(l["input"].get<std::string>().substr(1));
    if (v % 10 == 3) {
      EXPECT_EQ(l["verdict"], "error");
      EXPECT_EQ(l["exit_status"], 2);
      EXPECT_EQ(l["error"].get<std::string>().rfind("input error: ", 0), 0u) << l.dump();
    } else {
      EXPECT_EQ(readWholeFile(o.out / "reports" / std::string("k").append(std::to_string(v)).append(".json")), std::to_string(v));
    }
  }
  // A rerun does nothing; a changed file and changed options are done again.
  s = runBatch(items, o, work);
  EXPECT_EQ(s.skipped, 40);
  EXPECT_EQ(calls, 40);
  write(d.path / "db" / "m5.txt", "6");
  s = runBatch(items, o, work);
  EXPECT_EQ(s.run, 1);
  EXPECT_EQ(calls, 41);
  o.options["--margin"] = "0.2";
  s = runBatch(items, o, work);
  EXPECT_EQ(s.run, 40);
  // The summary counts the latest line per item.
  const json sum = mergeResults(o.out);
  EXPECT_EQ(sum["items"], 40);
  EXPECT_EQ(sum["verdicts"]["error"], 4);
  EXPECT_EQ(sum["verdicts"]["fail"], 15);  // 20 odd values but 3, 13, 23, 33 (errors) and 5 (now 6)
  EXPECT_EQ(sum["errors"].size(), 4u);
  ASSERT_FALSE(sum["worst"].empty());
  EXPECT_EQ(sum["worst"][0]["input"], "m39.txt");  // the most findings first
}

TEST(BatchRunner, AnItemStartedTwiceWithoutFinishingIsAnErrorNotARun) {
  TempDir d;
  write(d.path / "db" / "a.txt", "1");
  const std::vector<Item> items{{"a.txt", d.path / "db" / "a.txt", "a"}};
  BatchOptions o = options(d.path / "out");
  // Two starts without a result: what two crashes in this item leave behind.
  fs::create_directories(o.out);
  ResultLog started(o.out / "started-0-of-1.jsonl");
  const json marker{{"input", "a.txt"}, {"content_hash", contentHash(items[0].path)}, {"options_hash", optionsHash(o.command, o.options)}};
  started.append(marker);
  started.append(marker);
  // …and a temporary file a killed write left.
  write(o.out / "reports" / ".a.json.tmp.Xy12Zq", "half");
  write(o.out / "reports" / ".a.flags.json.tmp.Ab34Cd", "half");
  write(o.out / "reports" / ".other.json.tmp.Xy12Zq", "another shard's");
  bool called = false;
  runBatch(items, o, [&](const Item&) {
    called = true;
    return ItemWork{};
  });
  EXPECT_FALSE(called);
  const auto lines = readResultLines(resultsPath(o.out, o.shard));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["verdict"], "error");
  EXPECT_NE(lines[0]["error"].get<std::string>().find("started 2 times"), std::string::npos);
  EXPECT_FALSE(fs::exists(o.out / "reports" / ".a.json.tmp.Xy12Zq"));
  EXPECT_FALSE(fs::exists(o.out / "reports" / ".a.flags.json.tmp.Ab34Cd"));
  EXPECT_TRUE(fs::exists(o.out / "reports" / ".other.json.tmp.Xy12Zq"));
}

TEST(BatchMerge, HeatMapAndReasonsByFrequency) {
  std::vector<json> lines = {
      {{"input", "a"}, {"verdict", "fail"}, {"exit_status", 1}, {"counts", {{"JUMP", 1}, {"JOINT_LIMIT", 5}}},
       {"by_joint", {{"Elbow", {{"JOINT_LIMIT", 5}}}, {"Wrist", {{"JUMP", 1}}}}}, {"started_unix_ms", 1}, {"time_ms", 10.0}},
      {{"input", "b"}, {"verdict", "pass"}, {"exit_status", 0}, {"counts", json::object()}, {"started_unix_ms", 2}, {"time_ms", 20.0}},
      {{"input", "c"}, {"verdict", "fail"}, {"exit_status", 1}, {"counts", {{"JUMP", 2}}}, {"by_joint", {{"Wrist", {{"JUMP", 2}}}}},
       {"started_unix_ms", 3}, {"time_ms", 30.0}},
      {{"input", "b"}, {"verdict", "error"}, {"exit_status", 2}, {"error", "input error: x"}, {"started_unix_ms", 0}, {"time_ms", 1.0}},  // older
  };
  const json s = summarize(lines);
  EXPECT_EQ(s["items"], 3);
  EXPECT_EQ(s["verdicts"]["pass"], 1);
  EXPECT_FALSE(s["verdicts"].contains("error"));
  ASSERT_EQ(s["reasons"].size(), 2u);
  EXPECT_EQ(s["reasons"][0]["code"], "JOINT_LIMIT");  // 5 findings before JUMP's 3
  EXPECT_EQ(s["reasons"][1]["findings"], 3);
  EXPECT_EQ(s["reasons"][1]["items"], 2);
  EXPECT_EQ(s["heatmap"]["rows"][0]["name"], "Elbow");
  EXPECT_EQ(s["heatmap"]["rows"][1]["counts"], json::array({0, 3}));
  EXPECT_EQ(s["worst"][0]["input"], "a");
  EXPECT_NEAR(s["timing"]["item_ms"]["total"].get<double>(), 60.0, 1e-9);
  const std::string html = summaryHtml(s);
  EXPECT_NE(html.find("Elbow"), std::string::npos);
  EXPECT_NE(html.find("JOINT_LIMIT"), std::string::npos);
}
