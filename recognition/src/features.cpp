// MMM → recognizer features: root-relative body points in the heading frame, in body heights.
#include "mmmsim/recognition/features.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mmm_model.hpp"

namespace mmmsim::recognition {
namespace {

struct PointSite {
  const char* name;
  const char* site;  // MMM scoring site
};
// Scoring sites of models::buildMmm, in featurePoints() order.
constexpr PointSite kSites[] = {{"l_elbow", "score_LE"}, {"l_hand", "score_LHand"}, {"r_elbow", "score_RE"},
                                {"r_hand", "score_RHand"}, {"neck", "score_BLN"},  {"head", "score_HeadTop"},
                                {"l_knee", "score_LK"},    {"l_foot", "score_LA"},   {"r_knee", "score_RK"},
                                {"r_foot", "score_RA"}};

// The MMM at H = 1 (body heights), built once; its kinematics is all the converter needs.
const models::ModelDescription& unitMmm() {
  static const models::ModelDescription description = [] {
    models::MmmParams params;
    params.height_m = 1.0;
    params.allowed_collisions = false;
    return models::buildMmm(params);
  }();
  return description;
}

}  // namespace

const std::vector<FeaturePointSpec>& featurePoints() {
  static const std::vector<FeaturePointSpec> points{
      {"l_elbow", "arms", "r_elbow", 0.5}, {"l_hand", "arms", "r_hand", 1.0}, {"r_elbow", "arms", "l_elbow", 0.5},
      {"r_hand", "arms", "l_hand", 1.0},   {"neck", "trunk", "neck", 1.0},    {"head", "head", "head", 0.5},
      {"l_knee", "legs", "r_knee", 0.5},   {"l_foot", "legs", "r_foot", 1.0}, {"r_knee", "legs", "l_knee", 0.5},
      {"r_foot", "legs", "l_foot", 1.0}};
  return points;
}

std::vector<std::string> featureGroups() { return {"arms", "trunk", "head", "legs"}; }

struct MmmToFeatures::Impl {
  FeatureOptions options;
  std::vector<std::string> points;
  std::vector<double> weights;
  std::vector<int> site_body;              // per selected point
  std::vector<Eigen::Vector3d> site_pos;   // in its body [body heights]
  std::vector<int> partner;                // per selected point: its mirror image's index
  std::vector<int> qpos_from_mmm;          // per description joint: MMM vector index (−1: root translation, kept 0)
  int rt = 0, p = 0, vt6 = 0;              // MMM offsets of RT, P, VT6
  mutable Eigen::VectorXd qpos;
  mutable std::vector<models::Pose> poses;
};

MmmToFeatures::MmmToFeatures(const FeatureOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  if (!(options.rate_hz > 0 && std::isfinite(options.rate_hz))) throw UsageError("features: rate must be > 0 Hz");
  const std::vector<std::string> groups = featureGroups();
  for (const std::string& g : options.groups)
    if (std::find(groups.begin(), groups.end(), g) == groups.end())
      throw UsageError("features: unknown joint group '" + g + "' (arms, trunk, head, legs)");
  std::set<std::string> known;
  for (const FeaturePointSpec& p : featurePoints()) known.insert(p.name);
  for (const auto& [name, w] : options.weights) {
    if (!known.count(name)) throw UsageError("features: unknown point '" + name + "' in the weights");
    if (!(w >= 0 && std::isfinite(w))) throw UsageError("features: the weight of '" + name + "' must be ≥ 0");
  }
  const models::ModelDescription& d = unitMmm();
  for (size_t i = 0; i < featurePoints().size(); ++i) {
    const FeaturePointSpec& spec = featurePoints()[i];
    if (std::find(options.groups.begin(), options.groups.end(), spec.group) == options.groups.end()) continue;
    const auto w = options.weights.find(spec.name);
    m.points.push_back(spec.name);
    m.weights.push_back(w == options.weights.end() ? spec.default_weight : w->second);
    bool found = false;
    for (int b = 0; b < d.bodyCount() && !found; ++b)
      for (const models::SiteDesc& s : d.body(b).sites)
        if (s.name == kSites[i].site) {
          m.site_body.push_back(b);
          m.site_pos.push_back(s.pos);
          found = true;
          break;
        }
    if (!found) throw std::logic_error(std::string("features: the MMM has no site ") + kSites[i].site);
  }
  if (m.points.empty()) throw UsageError("features: no joint group selected");
  double total = 0;
  for (double w : m.weights) total += w;
  if (!(total > 0)) throw UsageError("features: every selected point has weight 0");

  for (const std::string& name : m.points) {
    const auto spec = std::find_if(featurePoints().begin(), featurePoints().end(), [&](const FeaturePointSpec& s) { return s.name == name; });
    m.partner.push_back(static_cast<int>(std::find(m.points.begin(), m.points.end(), spec->mirror) - m.points.begin()));
  }

  const LayoutPtr& layout = mmmLayout();
  m.qpos_from_mmm.resize(static_cast<size_t>(d.dof()));
  for (int q = 0; q < d.dof(); ++q) {
    const std::string& name = d.joint(q).name;
    const int index = layout->componentIndex(name);
    if (index < 0) throw std::logic_error("features: MMM joint " + name + " is not in the MMM layout");
    m.qpos_from_mmm[static_cast<size_t>(q)] = layout->componentKind(index) == JointKind::Translation ? -1 : index;
  }
  m.rt = layout->at("RT").offset;
  m.p = layout->at("P").offset;
  m.vt6 = layout->at("VT6").offset;
  m.qpos = Eigen::VectorXd::Zero(d.dof());
  m.poses.resize(static_cast<size_t>(d.bodyCount()));
}

MmmToFeatures::~MmmToFeatures() = default;
MmmToFeatures::MmmToFeatures(MmmToFeatures&&) noexcept = default;
MmmToFeatures& MmmToFeatures::operator=(MmmToFeatures&&) noexcept = default;

const FeatureOptions& MmmToFeatures::options() const { return impl_->options; }
const std::vector<std::string>& MmmToFeatures::points() const { return impl_->points; }
const std::vector<double>& MmmToFeatures::weights() const { return impl_->weights; }
int MmmToFeatures::dim() const { return 3 * static_cast<int>(impl_->points.size()); }

void MmmToFeatures::frame(const double* mmm, double* features) const {
  const Impl& m = *impl_;
  for (size_t q = 0; q < m.qpos_from_mmm.size(); ++q) {
    const int i = m.qpos_from_mmm[q];
    m.qpos[static_cast<Eigen::Index>(q)] = i < 0 ? 0.0 : mmm[i];
  }
  models::forwardKinematics(unitMmm(), m.qpos, m.poses);
  // Heading: the twist about world z of the effective torso rotation (root·pelvis·vt6), which f1's
  // projection keeps exactly, so tracked (hmc → MMM) and captured motions share it.
  const Eigen::Matrix3d R_world_torso = composeXZY(mmm[m.rt], mmm[m.rt + 1], mmm[m.rt + 2]) *
                                        composeXZY(mmm[m.p], mmm[m.p + 1], mmm[m.p + 2]) *
                                        composeXZY(mmm[m.vt6], mmm[m.vt6 + 1], mmm[m.vt6 + 2]);
  const double psi = std::atan2(R_world_torso(1, 0) - R_world_torso(0, 1), R_world_torso(0, 0) + R_world_torso(1, 1));
  const Eigen::Matrix3d R_heading_world = Rz(psi).transpose();
  const Eigen::Vector3d p_world_root = m.poses[0].p_m;
  const bool mirror = m.options.mirror;
  for (size_t k = 0; k < m.points.size(); ++k) {
    const Eigen::Vector3d p = R_heading_world * (m.poses[static_cast<size_t>(m.site_body[k])].apply(m.site_pos[k]) - p_world_root);
    double* out = features + 3 * k;
    out[0] = p.x();
    out[1] = p.y();
    out[2] = p.z();
  }
  if (mirror) {
    double tmp[3 * 10];
    std::copy(features, features + dim(), tmp);
    for (size_t k = 0; k < m.points.size(); ++k) {
      const int j = m.partner[k];
      features[3 * k] = -tmp[3 * j];
      features[3 * k + 1] = tmp[3 * j + 1];
      features[3 * k + 2] = tmp[3 * j + 2];
    }
  }
}

FeatureSequence MmmToFeatures::operator()(const Motion& mmm) const {
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name() || mmm.dof() != mmmLayout()->dof())
    throw InputError("features: the motion is in layout '" + (mmm.layout ? mmm.layout->name() : std::string("none")) +
                     "', recognition needs the MMM (52 DoF)");
  if (mmm.frameCount() < 2) throw InputError("features: the motion has " + std::to_string(mmm.frameCount()) + " frame(s), at least 2 are needed");
  const Impl& m = *impl_;
  FeatureSequence f;
  f.points = m.points;
  f.weights = m.weights;
  f.rate_hz = m.options.rate_hz;
  f.t0_ms = mmm.timestamps_ms.front();
  const double step_ms = 1000.0 / m.options.rate_hz;
  const int frames = 1 + static_cast<int>(std::floor(mmm.durationMs() / step_ms + 1e-9));
  f.values.resize(std::max(frames, 2), dim());
  Eigen::VectorXd q(mmm.dof());
  size_t seg = 0;
  for (int k = 0; k < f.values.rows(); ++k) {
    const double t = std::min(f.t0_ms + k * step_ms, mmm.timestamps_ms.back());
    while (seg + 2 < mmm.timestamps_ms.size() && mmm.timestamps_ms[seg + 1] < t) ++seg;
    const double t0 = mmm.timestamps_ms[seg], t1 = mmm.timestamps_ms[seg + 1];
    const double s = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    q = (1 - s) * mmm.frames.row(static_cast<Eigen::Index>(seg)).transpose() +
        s * mmm.frames.row(static_cast<Eigen::Index>(seg + 1)).transpose();
    frame(q.data(), f.values.row(k).data());
  }
  return f;
}

FeatureSequence mmmToFeatures(const Motion& mmm, const FeatureOptions& options) { return MmmToFeatures(options)(mmm); }

FeatureSequence mirrored(const FeatureSequence& features) {
  FeatureSequence out = features;
  for (size_t k = 0; k < features.points.size(); ++k) {
    std::string partner;
    for (const FeaturePointSpec& s : featurePoints())
      if (s.name == features.points[k]) partner = s.mirror;
    const auto it = std::find(features.points.begin(), features.points.end(), partner);
    if (it == features.points.end()) throw std::invalid_argument("mirrored: point " + features.points[k] + " has no partner '" + partner + "'");
    const Eigen::Index j = 3 * (it - features.points.begin());
    const Eigen::Index c = 3 * static_cast<Eigen::Index>(k);
    out.values.col(c) = -features.values.col(j);
    out.values.col(c + 1) = features.values.col(j + 1);
    out.values.col(c + 2) = features.values.col(j + 2);
  }
  return out;
}

FrameMatrix resampleFrames(const FrameMatrix& values, int frames) {
  if (frames < 2) throw std::invalid_argument("resampleFrames: at least 2 frames");
  FrameMatrix out(frames, values.cols());
  const Eigen::Index n = values.rows();
  for (int k = 0; k < frames; ++k) {
    if (n == 1) {
      out.row(k) = values.row(0);
      continue;
    }
    const double x = static_cast<double>(k) * static_cast<double>(n - 1) / (frames - 1);
    const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), n - 2);
    const double s = x - static_cast<double>(i);
    out.row(k) = (1 - s) * values.row(i) + s * values.row(i + 1);
  }
  return out;
}

}  // namespace mmmsim::recognition
