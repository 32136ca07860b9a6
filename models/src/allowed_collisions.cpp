#include "mmmsim/models/allowed_collisions.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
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

// Body pairs in contact (penetrating or touching) in the current mjData state.
void contactsNow(const mjModel* m, mjData* d, std::set<BodyPair>& out) {
  out.clear();
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_collision(m, d);
  for (int i = 0; i < d->ncon; ++i) {
    int b1 = m->geom_bodyid[d->contact[i].geom1], b2 = m->geom_bodyid[d->contact[i].geom2];
    if (b1 == b2) continue;
    if (b1 > b2) std::swap(b1, b2);
    out.insert({b1, b2});
  }
}

std::string percent(double f) { return fmt::format("{:.1f}", 100.0 * f); }

}  // namespace

AcmReport computeAllowedCollisions(const ModelDescription& description, const AcmOptions& options) {
  const ModelDescription bare = description.withExcludes({});
  std::unique_ptr<mjModel, ModelDeleter> m(compileMjcf(writeMjcf(bare), bare.name() + ".xml"));
  m->opt.disableflags |= mjDSBL_FILTERPARENT;  // see every pair; adjacency is decided here
  m->nconmax = std::max(m->nconmax, 20 * m->ngeom * m->ngeom);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));

  // Bodies with at least one collision geom (contype or conaffinity set).
  std::vector<int> colliding;
  for (int b = 1; b < m->nbody; ++b) {
    for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g)
      if (m->geom_contype[g] || m->geom_conaffinity[g]) {
        colliding.push_back(b);
        break;
      }
  }
  auto weld = [&](int b) { return m->body_weldid[b]; };
  auto adjacent = [&](int a, int b) {
    const int wa = weld(a), wb = weld(b);
    return wa == wb || (wa > 0 && weld(m->body_parentid[wa]) == wb) || (wb > 0 && weld(m->body_parentid[wb]) == wa);
  };

  std::set<BodyPair> now;
  mju_zero(d->qpos, m->nq);
  contactsNow(m.get(), d.get(), now);
  const std::set<BodyPair> zero_pose = now;

  std::map<BodyPair, int> hits;
  std::mt19937_64 rng(options.seed);
  for (int s = 0; s < options.samples; ++s) {
    for (int j = 0; j < m->njnt; ++j) {
      const int adr = m->jnt_qposadr[j];
      const bool slide = m->jnt_type[j] == mjJNT_SLIDE;
      double lo, hi;
      if (m->jnt_limited[j]) {
        lo = m->jnt_range[2 * j];
        hi = m->jnt_range[2 * j + 1];
      } else if (slide) {
        lo = -options.unlimited_slide_m;
        hi = options.unlimited_slide_m;
      } else {
        lo = -options.unlimited_range;
        hi = options.unlimited_range;
      }
      d->qpos[adr] = lo + (hi - lo) * unit(rng);
    }
    contactsNow(m.get(), d.get(), now);
    for (const BodyPair& p : now) ++hits[p];
  }

  AcmReport report;
  report.model = description.name();
  report.options = options;
  for (size_t i = 0; i < colliding.size(); ++i) {
    for (size_t k = i + 1; k < colliding.size(); ++k) {
      const BodyPair p{colliding[i], colliding[k]};
      const std::string n1 = mj_id2name(m.get(), mjOBJ_BODY, p.first), n2 = mj_id2name(m.get(), mjOBJ_BODY, p.second);
      const double fraction = options.samples > 0 ? static_cast<double>(hits[p]) / options.samples : 0.0;
      AcmEntry e{n1, n2, ExcludeReason::Adjacent, fraction, ""};
      if (adjacent(p.first, p.second)) {
        e.text = "adjacent";
      } else if (zero_pose.count(p)) {
        e.reason = ExcludeReason::ZeroPose;
        e.text = "zero pose (in contact in " + percent(fraction) + " % of " + std::to_string(options.samples) + " samples)";
      } else if (options.samples > 0 && fraction >= options.always_fraction) {
        e.reason = ExcludeReason::Always;
        e.text = "colliding in " + percent(fraction) + " % of " + std::to_string(options.samples) + " samples";
      } else {
        report.checked.emplace_back(n1, n2);
        continue;
      }
      report.excluded.push_back(e);
    }
  }
  return report;
}

ModelDescription applyAllowedCollisions(const ModelDescription& description, const AcmReport& report) {
  std::vector<ContactExclude> ex;
  for (const AcmEntry& e : report.excluded) ex.push_back({e.body1, e.body2, e.text});
  return description.withExcludes(std::move(ex));
}

std::string formatAcmReportText(const AcmReport& r) {
  std::string s = fmt::format("# allowed-collision list of model '{}': {} pairs excluded, {} pairs checked\n"
                              "# samples {}, seed {}, threshold {} %\n",
                              r.model, r.excluded.size(), r.checked.size(), r.options.samples, r.options.seed,
                              percent(r.options.always_fraction));
  for (const AcmEntry& e : r.excluded) s += fmt::format("exclude {} {}: {}\n", e.body1, e.body2, e.text);
  for (const auto& [a, b] : r.checked) s += fmt::format("check {} {}\n", a, b);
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
  for (const auto& [a, b] : r.checked) ch.push_back({a, b});
  j["checked"] = ch;
  return j.dump(2) + "\n";
}

}  // namespace mmmsim::models
