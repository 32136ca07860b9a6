// Stance pins, swing paths and flight handling of the robot's feet (see foot_plan.hpp).
#include "foot_plan.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim::converters::robot_retarget_detail {

constexpr double kMoveEnvelope = kSwingMoveShare;
namespace {

using Eigen::Vector3d;
using Pins = std::vector<std::optional<Vector3d>>;

struct Phase {
  int first, last;
};

std::vector<Phase> phasesOf(const Pins& pins) {
  std::vector<Phase> out;
  const int n = static_cast<int>(pins.size());
  for (int k = 0; k < n; ++k) {
    if (!pins[static_cast<size_t>(k)]) continue;
    int e = k;
    while (e + 1 < n && pins[static_cast<size_t>(e + 1)] && *pins[static_cast<size_t>(e + 1)] == *pins[static_cast<size_t>(k)]) ++e;
    out.push_back({k, e});
    k = e;
  }
  return out;
}

/// Sets the pins of the phase starting at `first` to `p`.
void repin(Pins& pins, int first, const Vector3d& p) {
  const Vector3d old = *pins[static_cast<size_t>(first)];
  for (size_t k = static_cast<size_t>(first); k < pins.size() && pins[k] && *pins[k] == old; ++k) pins[k] = p;
}

bool anyStance(const std::vector<Pins>& pins, int k) {
  for (const Pins& p : pins)
    if (p[static_cast<size_t>(k)]) return true;
  return false;
}

/// Flight phases → support: the take-off feet stay pinned through the flight (and a foot that
/// also lands stays on its take-off pin), everything later is shifted back by the displacement.
void flightsToSupport(std::vector<Pins>& pins, FootPlan& plan) {
  const int n = static_cast<int>(plan.shift_m.size());
  Vector3d total = Vector3d::Zero();
  for (int k = 1; k < n; ++k) {
    if (anyStance(pins, k) || !anyStance(pins, k - 1)) continue;
    int b = k;
    while (b < n && !anyStance(pins, b)) ++b;
    if (b == n) break;  // the motion ends in the air: nothing to land on
    const int a = k, land = b;
    // The displacement of the feet that both took off and land (none: one foot took off, the
    // other lands — a run's flight; the take-off foot stays down until the other lands).
    Vector3d d = Vector3d::Zero();
    int both = 0;
    for (Pins& p : pins)
      if (p[static_cast<size_t>(a - 1)] && p[static_cast<size_t>(land)])
        d += *p[static_cast<size_t>(land)] - *p[static_cast<size_t>(a - 1)], ++both;
    if (both) d /= both;
    d.z() = 0;
    for (int j = a; j < land; ++j) plan.shift_m[static_cast<size_t>(j)] = -total - d * double(j - a + 1) / double(land - a + 1);
    total += d;
    for (int j = land; j < n; ++j) {
      plan.shift_m[static_cast<size_t>(j)] = -total;
      for (Pins& p : pins)
        if (p[static_cast<size_t>(j)]) p[static_cast<size_t>(j)]->head<2>() -= d.head<2>();
    }
    for (Pins& p : pins) {
      if (!p[static_cast<size_t>(a - 1)]) continue;
      const Vector3d keep = *p[static_cast<size_t>(a - 1)];
      for (int j = a; j < land; ++j) p[static_cast<size_t>(j)] = keep;
      if (p[static_cast<size_t>(land)]) repin(p, land, keep);
    }
    ++plan.flights;
    plan.flight_frames += land - a;
    plan.largest_flight_shift_m = std::max(plan.largest_flight_shift_m, d.norm());
    k = land;
  }
}

/// Every hand-over (foot b touches down while a is the only one standing) gets a double support of
/// at least min_double_support_s: a's lift-off later and b's touch-down earlier by half the
/// shortfall each, as far as their swings keep min_swing_s. The CoM moves from foot to foot there.
void lengthenDoubleSupports(std::vector<Pins>& pins, const std::vector<double>& t, const FootPlanSettings& s, FootPlan& plan) {
  if (!(s.min_double_support_s > 0)) return;
  const int n = static_cast<int>(t.size());
  auto frameAt = [&](double time) { return static_cast<int>(std::lower_bound(t.begin(), t.end(), time) - t.begin()); };
  for (size_t b = 0; b < pins.size(); ++b) {
    for (const Phase& pb : phasesOf(pins[b])) {
      const int tb = pb.first;
      if (tb == 0) continue;
      for (size_t a = 0; a < pins.size(); ++a) {
        if (a == b || !pins[a][static_cast<size_t>(tb - 1)]) continue;
        Phase pa{tb - 1, tb - 1};
        for (const Phase& ph : phasesOf(pins[a]))
          if (ph.first <= tb - 1 && tb - 1 <= ph.last) pa = ph;
        const double overlap_s = pa.last >= tb ? t[static_cast<size_t>(pa.last)] - t[static_cast<size_t>(tb)] : -(t[static_cast<size_t>(tb)] - t[static_cast<size_t>(tb - 1)]);
        if (overlap_s >= s.min_double_support_s) continue;
        const double half_s = 0.5 * (s.min_double_support_s - overlap_s);
        // a's next touch-down and b's previous lift-off bound the moves
        int a_next = n, b_prev = -1;
        for (int k = pa.last + 1; k < n; ++k)
          if (pins[a][static_cast<size_t>(k)]) { a_next = k; break; }
        for (int k = tb - 1; k >= 0; --k)
          if (pins[b][static_cast<size_t>(k)]) { b_prev = k; break; }
        const double a_limit = a_next < n ? t[static_cast<size_t>(a_next)] - s.min_swing_s : t.back();
        const double b_limit = b_prev >= 0 ? t[static_cast<size_t>(b_prev)] + s.min_swing_s : t.front();
        const int a_end = std::min(frameAt(std::min(t[static_cast<size_t>(std::max(pa.last, tb))] + half_s, a_limit)), n - 1);
        const int b_start = std::max(frameAt(std::max(t[static_cast<size_t>(tb)] - half_s, b_limit)), 0);
        const Vector3d p_a = *pins[a][static_cast<size_t>(pa.last)], p_b = *pins[b][static_cast<size_t>(tb)];
        for (int k = pa.last + 1; k <= a_end; ++k) pins[a][static_cast<size_t>(k)] = p_a;
        for (int k = b_start; k < tb; ++k) pins[b][static_cast<size_t>(k)] = p_b;
        ++plan.lengthened_double_supports;
      }
    }
  }
}

}  // namespace

FootPlan planFeet(const FootPlanInput& in, const FootPlanSettings& s) {
  const int n = static_cast<int>(in.t_s.size());
  const size_t feet = in.pins.size();
  FootPlan plan;
  plan.shift_m.assign(static_cast<size_t>(n), Vector3d::Zero());
  std::vector<Pins> pins = in.pins;
  if (s.flight_to_support) flightsToSupport(pins, plan);
  plan.stance.assign(feet, std::vector<char>(static_cast<size_t>(n), 0));
  plan.target = pins;
  plan.lift_m.assign(feet, std::vector<double>(static_cast<size_t>(n), 0.0));
  for (size_t f = 0; f < feet; ++f) {
    Pins& p = pins[f];
    // A short swing that comes back to its place is the foot shuffling: it stays down.
    std::vector<Phase> phases = phasesOf(p);
    for (size_t i = 1; i < phases.size(); ++i) {
      const Phase &a = phases[i - 1], &b = phases[i];
      const Vector3d &pa = *p[static_cast<size_t>(a.last)], &pb = *p[static_cast<size_t>(b.first)];
      if (in.t_s[static_cast<size_t>(b.first)] - in.t_s[static_cast<size_t>(a.last)] < s.merge_s &&
          (pb - pa).head<2>().norm() < s.merge_distance_m) {
        for (int k = a.last + 1; k < b.first; ++k) p[static_cast<size_t>(k)] = pa;
        repin(p, b.first, pa);
        ++plan.merged_swings;
      }
    }
  }
  lengthenDoubleSupports(pins, in.t_s, s, plan);
  for (size_t f = 0; f < feet; ++f) {
    Pins& p = pins[f];
    const std::vector<Phase> phases = phasesOf(p);
    plan.target[f] = p;
    for (const Phase& ph : phases)
      for (int k = ph.first; k <= ph.last; ++k) plan.stance[f][static_cast<size_t>(k)] = 1;
    const auto& ankle = in.mmm_ankle_m[f];
    // Before the first and after the last stance: the first pass's foot, kept above the clearance
    // beyond the ramp from (to) its stance.
    if (!phases.empty()) {
      const double t_first = in.t_s[static_cast<size_t>(phases.front().first)], t_last = in.t_s[static_cast<size_t>(phases.back().last)];
      const double floor_site_z = p[static_cast<size_t>(phases.front().first)]->z();
      // `pin`: the stance next to it. Sideways the foot stays on it while low (as a swing) and
      // joins the first pass's foot as it rises clear of the floor.
      auto free = [&](int k, double envelope, const Vector3d& pin) {
        Vector3d q = in.site_m[f][static_cast<size_t>(k)];
        const double u = std::clamp((envelope - kMoveEnvelope) / (1.0 - kMoveEnvelope), 0.0, 1.0);
        q.head<2>() = pin.head<2>() + u * u * (3.0 - 2.0 * u) * (q.head<2>() - pin.head<2>());
        q.z() = std::max(q.z(), floor_site_z + s.clearance_m * envelope);
        plan.target[f][static_cast<size_t>(k)] = q;
        plan.lift_m[f][static_cast<size_t>(k)] = s.clearance_m * envelope;
      };
      const Vector3d first_pin = *p[static_cast<size_t>(phases.front().first)], last_pin = *p[static_cast<size_t>(phases.back().last)];
      for (int k = 0; k < phases.front().first; ++k) free(k, std::min(1.0, (t_first - in.t_s[static_cast<size_t>(k)]) / s.ramp_s), first_pin);
      for (int k = phases.back().last + 1; k < n; ++k) free(k, std::min(1.0, (in.t_s[static_cast<size_t>(k)] - t_last) / s.ramp_s), last_pin);
    }
    for (size_t i = 1; i < phases.size(); ++i) {
      const int lo = phases[i - 1].last, hi = phases[i].first;  // the last stance frame, the touch-down frame
      const Vector3d &p0 = *p[static_cast<size_t>(lo)], &p1 = *p[static_cast<size_t>(hi)];
      double path = 0;
      std::vector<double> along(static_cast<size_t>(hi - lo + 1), 0.0);
      for (int k = lo + 1; k <= hi; ++k)
        along[static_cast<size_t>(k - lo)] = path +=
            (ankle[static_cast<size_t>(k)] - ankle[static_cast<size_t>(k - 1)]).head<2>().norm();
      const double t0 = in.t_s[static_cast<size_t>(lo)], t1 = in.t_s[static_cast<size_t>(hi)];
      const double ramp_s = std::max(1e-3, std::min(s.ramp_s, (t1 - t0) / 3));
      const auto envelopeAt = [&](double t) { return std::min({1.0, (t - t0) / ramp_s, (t1 - t) / ramp_s}); };
      const auto humanShare = [&](int k) {
        return path > 1e-3 ? along[static_cast<size_t>(k - lo)] / path : (in.t_s[static_cast<size_t>(k)] - t0) / (t1 - t0);
      };
      // The foot moves sideways only while it is clear of the floor (envelope ≥ kMoveEnvelope):
      // low and moving, even slowly, is what FOOT_SKATING calls a sliding stance foot, and a
      // slower timing makes every ramp slow. The human's progress is squeezed into that window.
      double share_from = 0, share_to = 1;
      bool window = false;
      for (int k = lo + 1; k < hi; ++k)
        if (envelopeAt(in.t_s[static_cast<size_t>(k)]) >= kMoveEnvelope) {
          if (!window) share_from = humanShare(k - 1), window = true;
          share_to = humanShare(k + 1);
        }
      for (int k = lo + 1; k < hi; ++k) {
        const double t = in.t_s[static_cast<size_t>(k)];
        const double envelope = envelopeAt(t);
        const double share = !window ? humanShare(k)
                           : envelope < kMoveEnvelope ? (t - t0 < t1 - t ? 0.0 : 1.0)
                           : share_to - share_from > 1e-9 ? std::clamp((humanShare(k) - share_from) / (share_to - share_from), 0.0, 1.0)
                                                          : 0.5;
        const double bump = s.clearance_m * envelope;
        // the human's own lift too, within the same ramps (a lengthened stance may end with the human foot up)
        const double human_lift = envelope * in.leg_ratio * std::max(0.0, ankle[static_cast<size_t>(k)].z() - in.mmm_standing_ankle_z_m[f]);
        Vector3d q = p0 + share * (p1 - p0);
        q.z() = p0.z() + std::max(bump, human_lift);
        plan.target[f][static_cast<size_t>(k)] = q;
        plan.lift_m[f][static_cast<size_t>(k)] = bump;
      }
    }
  }
  return plan;
}

}  // namespace mmmsim::converters::robot_retarget_detail
