#include "mmmsim/models/allowed_collisions.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mujoco_compile.hpp"

namespace mmmsim::models {

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Uniform double in [0, 1) from 53 random bits (std distributions are implementation-defined;
// this keeps the samples, and so the list, identical on every platform).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

using BodyPair = std::pair<int, int>;  // MuJoCo body ids, first < second

// The collision geoms of each body (contype or conaffinity set).
std::vector<std::vector<int>> collisionGeoms(const mjModel* m) {
  std::vector<std::vector<int>> geoms(static_cast<size_t>(m->nbody));
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_contype[g] || m->geom_conaffinity[g]) geoms[static_cast<size_t>(m->geom_bodyid[g])].push_back(g);
  return geoms;
}

// True when any geom pair of the two bodies penetrates (MuJoCo's narrow phase, margin 0, with
// its contype/conaffinity rule and bounding-sphere test), after mj_kinematics.
bool bodiesTouch(const mjModel* m, const mjData* d, const std::vector<int>& g1, const std::vector<int>& g2) {
  mjContact con[mjMAXCONPAIR];
  for (int a : g1)
    for (int b : g2) {
      if (!((m->geom_contype[a] & m->geom_conaffinity[b]) || (m->geom_contype[b] & m->geom_conaffinity[a]))) continue;
      const double dx = d->geom_xpos[3 * a] - d->geom_xpos[3 * b], dy = d->geom_xpos[3 * a + 1] - d->geom_xpos[3 * b + 1],
                   dz = d->geom_xpos[3 * a + 2] - d->geom_xpos[3 * b + 2];
      const double r = m->geom_rbound[a] + m->geom_rbound[b];
      if (dx * dx + dy * dy + dz * dz > r * r) continue;
      int g_lo = a, g_hi = b;
      if (m->geom_type[g_lo] > m->geom_type[g_hi]) std::swap(g_lo, g_hi);
      mjfCollision collide = mjCOLLISIONFUNC[m->geom_type[g_lo]][m->geom_type[g_hi]];
      if (!collide) continue;
      const int n = collide(m, d, con, g_lo, g_hi, 0.0);
      for (int i = 0; i < n; ++i)
        if (con[i].dist < 0) return true;
    }
  return false;
}

std::string percent(double f) { return fmt::format("{:.1f}", 100.0 * f); }

}  // namespace

AcmReport computeAllowedCollisions(const ModelDescription& description, const AcmOptions& options) {
  const ModelDescription bare = description.withExcludes({});
  std::unique_ptr<mjModel, ModelDeleter> m(compileMjcf(writeMjcf(bare), bare.name() + ".xml"));
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  const std::vector<std::vector<int>> geoms = collisionGeoms(m.get());

  std::vector<int> colliding;  // bodies with collision geoms, in body order
  for (int b = 1; b < m->nbody; ++b)
    if (!geoms[static_cast<size_t>(b)].empty()) colliding.push_back(b);
  auto weld = [&](int b) { return m->body_weldid[b]; };
  auto adjacent = [&](int a, int b) {
    const int wa = weld(a), wb = weld(b);
    return wa == wb || (wa > 0 && weld(m->body_parentid[wa]) == wb) || (wb > 0 && weld(m->body_parentid[wb]) == wa);
  };

  // Classify: adjacent, in contact in the zero pose, or a candidate to be sampled.
  mju_zero(d->qpos, m->nq);
  mj_kinematics(m.get(), d.get());
  std::vector<BodyPair> pairs;
  std::map<BodyPair, ExcludeReason> decided;
  for (size_t i = 0; i < colliding.size(); ++i)
    for (size_t k = i + 1; k < colliding.size(); ++k) {
      const BodyPair p{colliding[i], colliding[k]};
      pairs.push_back(p);
      if (adjacent(p.first, p.second))
        decided[p] = ExcludeReason::Adjacent;
      else if (bodiesTouch(m.get(), d.get(), geoms[static_cast<size_t>(p.first)], geoms[static_cast<size_t>(p.second)]))
        decided[p] = ExcludeReason::ZeroPose;
    }
  std::vector<BodyPair> candidates;
  for (const BodyPair& p : pairs)
    if (!decided.count(p)) candidates.push_back(p);

  std::vector<int> hits(candidates.size(), 0);
  std::mt19937_64 rng(options.seed);
  for (int s = 0; s < options.samples; ++s) {
    for (int j = 0; j < m->njnt; ++j) {
      const bool slide = m->jnt_type[j] == mjJNT_SLIDE;
      double lo, hi;
      if (m->jnt_limited[j]) {
        lo = m->jnt_range[2 * j];
        hi = m->jnt_range[2 * j + 1];
      } else {
        hi = slide ? options.unlimited_slide_m : options.unlimited_range;
        lo = -hi;
      }
      d->qpos[m->jnt_qposadr[j]] = lo + (hi - lo) * unit(rng);
    }
    mj_kinematics(m.get(), d.get());
    for (size_t c = 0; c < candidates.size(); ++c)
      if (bodiesTouch(m.get(), d.get(), geoms[static_cast<size_t>(candidates[c].first)], geoms[static_cast<size_t>(candidates[c].second)]))
        ++hits[c];
  }

  AcmReport report;
  report.model = description.name();
  report.options = options;
  size_t c = 0;
  for (const BodyPair& p : pairs) {
    const std::string n1 = mj_id2name(m.get(), mjOBJ_BODY, p.first), n2 = mj_id2name(m.get(), mjOBJ_BODY, p.second);
    if (auto it = decided.find(p); it != decided.end()) {
      report.excluded.push_back({n1, n2, it->second, 0.0, it->second == ExcludeReason::Adjacent ? "adjacent" : "zero pose"});
      continue;
    }
    const double fraction = options.samples > 0 ? static_cast<double>(hits[c++]) / options.samples : 0.0;
    if (options.samples > 0 && fraction >= options.always_fraction) {
      report.excluded.push_back({n1, n2, ExcludeReason::Always, fraction,
                                 "colliding in " + percent(fraction) + " % of " + std::to_string(options.samples) + " samples"});
    } else {
      report.checked.emplace_back(n1, n2);
      report.checked_fraction.push_back(fraction);
    }
  }
  return report;
}

ModelDescription applyAllowedCollisions(const ModelDescription& description, const AcmReport& report) {
  std::vector<ContactExclude> ex;
  for (const AcmEntry& e : report.excluded) ex.push_back({e.body1, e.body2, e.text});
  return description.withExcludes(std::move(ex));
}

ModelDescription withAllowedCollisions(const ModelDescription& description, const AcmOptions& options, AcmReport* report) {
  static std::mutex mutex;
  static std::map<std::string, AcmReport> cache;
  const std::string key = writeMjcf(description.withExcludes({})) +
                          fmt::format("\n{} {} {} {} {}", options.samples, options.seed, options.always_fraction,
                                      options.unlimited_range, options.unlimited_slide_m);
  AcmReport r;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) r = it->second;
  }
  if (r.model.empty()) {
    r = computeAllowedCollisions(description, options);
    std::lock_guard<std::mutex> lock(mutex);
    cache.emplace(key, r);
  }
  if (report) *report = r;
  return applyAllowedCollisions(description, r);
}

std::string formatAcmReportText(const AcmReport& r) {
  std::string s = fmt::format("# allowed-collision list of model '{}': {} pairs excluded, {} pairs checked\n"
                              "# samples {}, seed {}, threshold {} %\n",
                              r.model, r.excluded.size(), r.checked.size(), r.options.samples, r.options.seed,
                              percent(r.options.always_fraction));
  for (const AcmEntry& e : r.excluded) s += fmt::format("exclude {} {}: {}\n", e.body1, e.body2, e.text);
  for (size_t i = 0; i < r.checked.size(); ++i)
    s += fmt::format("check {} {}: in contact in {} % of samples\n", r.checked[i].first, r.checked[i].second,
                     percent(r.checked_fraction[i]));
  return s;
}

std::string formatAcmReportJson(const AcmReport& r) {
  nlohmann::ordered_json j;
  j["model"] = r.model;
  j["samples"] = r.options.samples;
  j["seed"] = r.options.seed;
  j["always_fraction"] = r.options.always_fraction;
  nlohmann::ordered_json ex = nlohmann::ordered_json::array();
  for (const AcmEntry& e : r.excluded) {
    const char* reason = e.reason == ExcludeReason::Adjacent ? "adjacent" : e.reason == ExcludeReason::ZeroPose ? "zero_pose" : "always";
    ex.push_back({{"body1", e.body1}, {"body2", e.body2}, {"reason", reason}, {"sample_fraction", e.sample_fraction}, {"text", e.text}});
  }
  j["excluded"] = ex;
  nlohmann::ordered_json ch = nlohmann::ordered_json::array();
  for (size_t i = 0; i < r.checked.size(); ++i)
    ch.push_back({{"body1", r.checked[i].first}, {"body2", r.checked[i].second}, {"sample_fraction", r.checked_fraction[i]}});
  j["checked"] = ch;
  return j.dump(2) + "\n";
}

}  // namespace mmmsim::models
