#include "mmmsim/models/mmm_markers.hpp"

#include <stdexcept>

#include "builder_util.hpp"

namespace mmmsim::models {

namespace {
using Attach = MarkerDef::Attach;
}  // namespace

const std::vector<MarkerDef>& kitMarkers() {
  // label, KIT node, reference body, attach, extra (reference point − joint centre), offset from
  // the KIT node (mmm.xml Sensor transforms, mm at H = 1000). Extras: HeadSegment = head top,
  // collarSegment = clavicle height, LeftHand/RightHandSegment = fingertips, LFx/RFx = toe joint
  // and LMrot/RMrot = metatarsal joint, both relative to the ankle as in mmm.xml.
  static const std::vector<MarkerDef> markers = {
    {"C7", "BLNsegment_joint", "BLN", Attach::Parent, {0, 0, 0}, {0, -38.9454, -0.688374}},
    {"CLAV", "BLNsegment_joint", "BLN", Attach::Parent, {0, 0, 0}, {-0.205368, 51.8562, -16.0151}},
    {"L3", "BPSegment_joint", "BP", Attach::Parent, {0, 0, 0}, {0, -50, 22.278}},
    {"LBHD", "HeadSegment_joint", "BUN", Attach::Self, {0, 0, 130}, {-28.4608, -32.9923, -50.3193}},
    {"LFHD", "HeadSegment_joint", "BUN", Attach::Self, {0, 0, 130}, {-28.4608, 31.9975, -50.3193}},
    {"RBHD", "HeadSegment_joint", "BUN", Attach::Self, {0, 0, 130}, {28.46, -32.9923, -50.3193}},
    {"RFHD", "HeadSegment_joint", "BUN", Attach::Self, {0, 0, 130}, {28.46, 31.9975, -50.3193}},
    {"LTIP", "LAsegment_joint", "LA", Attach::Parent, {0, 0, 0}, {-12.8329, 18.92, 103.84}},
    {"LANK", "LAy_joint", "LA", Attach::Self, {0, 0, 0}, {-22.9033, 4.86361e-07, -18.2531}},
    {"LHEE", "LAy_joint", "LA", Attach::Self, {0, 0, 0}, {0.458916, -33.2631, -15.4982}},
    {"LAEL", "LEsegment_joint", "LE", Attach::Parent, {0, 0, 0}, {-1.54455, -17.482, -2.20636}},
    {"LAOL", "LEsegment_joint", "LE", Attach::Parent, {0, 0, 0}, {12.4554, -15.5, -1.86715}},
    {"LUPA", "LEsegment_joint", "LE", Attach::Parent, {0, 0, 0}, {-19.8687, 2.6444, 126.53}},
    {"LTOE", "LFx_joint", "LA", Attach::Self, {-8.2, 77.5, -33.1}, {14.1863, 33.7441, -2.44184}},
    {"LASI", "LHsegment_joint", "LH", Attach::Parent, {0, 0, 0}, {-15.7722, 43.9811, 34.9948}},
    {"LHIP", "LHsegment_joint", "LH", Attach::Parent, {0, 0, 0}, {-45.15, 3.33725e-08, 0}},
    {"LPSI", "LHsegment_joint", "LH", Attach::Parent, {0, 0, 0}, {24.5, -60, 34.9948}},
    {"LKNE", "LKsegment_joint", "LK", Attach::Parent, {0, 0, 0}, {-26.7885, 3.33725e-08, 1.58173}},
    {"LTHI", "LKsegment_joint", "LK", Attach::Parent, {0, 0, 0}, {-32.78, 5.71972e-05, 61.28}},
    {"LMT1", "LMrot_joint", "LA", Attach::Self, {0.6, 23.8, -18.7}, {17.7316, 51.4544, -12.24}},
    {"LMT5", "LMrot_joint", "LA", Attach::Self, {0.6, 23.8, -18.7}, {-36.2073, 42.4769, -12.7363}},
    {"LBAK", "LSCsegment_joint", "LSC", Attach::Parent, {0, 0, 0}, {40.2164, -51.365, 7.07746}},
    {"LSHO", "LSsegment_joint", "LS", Attach::Parent, {0, 0, 0}, {-11.0491, -1.13565, 6.38902}},
    {"LFRA", "LWsegment_joint", "LW", Attach::Parent, {0, 0, 0}, {-15.4413, 0.93, 63.5425}},
    {"LWPS", "LWsegment_joint", "LW", Attach::Parent, {0, 0, 0}, {-2.49894, -15.9993, 0.167504}},
    {"LWTS", "LWsegment_joint", "LW", Attach::Parent, {0, 0, 0}, {-2.49895, 14.3563, 0.167504}},
    {"LHPS", "LeftHandSegment_joint", "LW", Attach::Self, {0, 0, -108}, {-9.65197, -21.7232, 78.9456}},
    {"LHTS", "LeftHandSegment_joint", "LW", Attach::Self, {0, 0, -108}, {-10.3235, 13.0487, 69.6834}},
    {"LIFD", "LeftHandSegment_joint", "LW", Attach::Self, {0, 0, -108}, {-7.41577, 14.2213, 14.536}},
    {"RTIP", "RAsegment_joint", "RA", Attach::Parent, {0, 0, 0}, {12.8313, 18.51, 177.87}},
    {"RANK", "RAy_joint", "RA", Attach::Self, {0, 0, 0}, {22.9, -4.19614e-07, -18.25}},
    {"RHEE", "RAy_joint", "RA", Attach::Self, {0, 0, 0}, {-0.460001, -33.2618, -15.4999}},
    {"RAEL", "REsegment_joint", "RE", Attach::Parent, {0, 0, 0}, {1.54, -17.482, -2.20636}},
    {"RAOL", "REsegment_joint", "RE", Attach::Parent, {0, 0, 0}, {-12.5, -15.5, -1.86715}},
    {"RUPA", "REsegment_joint", "RE", Attach::Parent, {0, 0, 0}, {19.8672, 2.6444, 126.53}},
    {"RTOE", "RFx_joint", "RA", Attach::Self, {9.4, 77.5, -33.0922}, {-15.3868, 33.7525, -2.49873}},
    {"RASI", "RHsegment_joint", "RH", Attach::Parent, {0, 0, 0}, {15.77, 43.9811, 34.9948}},
    {"RHIP", "RHsegment_joint", "RH", Attach::Parent, {0, 0, 0}, {45.15, 3.33725e-08, 0}},
    {"RPSI", "RHsegment_joint", "RH", Attach::Parent, {0, 0, 0}, {-24.5, -60, 34.9948}},
    {"RKNE", "RKsegment_joint", "RK", Attach::Parent, {0, 0, 0}, {26.793, 3.33733e-08, 1.58173}},
    {"RTHI", "RKsegment_joint", "RK", Attach::Parent, {0, 0, 0}, {39.81, 4.6559e-05, 140.46}},
    {"RMT1", "RMrot_joint", "RA", Attach::Self, {0.6, 23.8, -18.7}, {-18.9131, 51.6351, -12.2884}},
    {"RMT5", "RMrot_joint", "RA", Attach::Self, {0.6, 23.8, -18.7}, {35.0239, 42.6533, -12.7853}},
    {"RBAK", "RSCsegment_joint", "RSC", Attach::Parent, {0, 0, 0}, {-60.9917, -60.727, -48.1316}},
    {"RSHO", "RSsegment_joint", "RS", Attach::Parent, {0, 0, 0}, {11.0476, -1.13565, 6.38902}},
    {"RFRA", "RWsegment_joint", "RW", Attach::Parent, {0, 0, 0}, {15.4, 0.930038, 63.5425}},
    {"RWPS", "RWsegment_joint", "RW", Attach::Parent, {0, 0, 0}, {2.31349, -15.9993, 0.167504}},
    {"RWTS", "RWsegment_joint", "RW", Attach::Parent, {0, 0, 0}, {2.31349, 14.3563, 0.167504}},
    {"RHPS", "RightHandSegment_joint", "RW", Attach::Self, {0, 0, -108}, {8.67729, -22.2095, 76.666}},
    {"RHTS", "RightHandSegment_joint", "RW", Attach::Self, {0, 0, -108}, {9.3514, 14.9125, 69.1177}},
    {"RIFD", "RightHandSegment_joint", "RW", Attach::Self, {0, 0, -108}, {7.77317, 13.1986, 15.0756}},
    {"STRN", "collarSegment_joint", "BT", Attach::Self, {0, 0, 188}, {-0.205368, 60.7288, -80.5236}},
    {"T10", "collarSegment_joint", "BT", Attach::Self, {0, 0, 188}, {0, -62.5189, -111.766}},
  };
  return markers;
}

const std::vector<MarkerDef>& cmuMarkers() {
  // The CMU full-body set (Vicon "HumanRTKm"). No model file gives its positions: where the
  // landmark is the same as a KIT marker the KIT offset is used; the others (waist, elbow,
  // forearm, wrist bar, finger, shin) are placed on the landmark with the MMM proportions.
  // Zero pose: palms face the thighs, so the thumb side of the wrist is +y and the back of the
  // left hand faces −x.
  static const std::vector<MarkerDef> markers = {
      {"LFHD", "KIT LFHD", "BUN", Attach::Self, {0, 0, 130}, {-28.4608, 31.9975, -50.3193}},
      {"RFHD", "KIT RFHD", "BUN", Attach::Self, {0, 0, 130}, {28.46, 31.9975, -50.3193}},
      {"LBHD", "KIT LBHD", "BUN", Attach::Self, {0, 0, 130}, {-28.4608, -32.9923, -50.3193}},
      {"RBHD", "KIT RBHD", "BUN", Attach::Self, {0, 0, 130}, {28.46, -32.9923, -50.3193}},
      {"C7", "KIT C7", "BLN", Attach::Parent, {0, 0, 0}, {0, -38.9454, -0.688374}},
      {"T10", "KIT T10", "BT", Attach::Self, {0, 0, 188}, {0, -62.5189, -111.766}},
      {"CLAV", "KIT CLAV", "BLN", Attach::Parent, {0, 0, 0}, {-0.205368, 51.8562, -16.0151}},
      {"STRN", "KIT STRN", "BT", Attach::Self, {0, 0, 188}, {-0.205368, 60.7288, -80.5236}},
      {"RBAC", "KIT RBAK", "RSC", Attach::Parent, {0, 0, 0}, {-60.9917, -60.727, -48.1316}},
      {"LSHO", "KIT LSHO", "LS", Attach::Parent, {0, 0, 0}, {-11.0491, -1.13565, 6.38902}},
      {"RSHO", "KIT RSHO", "RS", Attach::Parent, {0, 0, 0}, {11.0476, -1.13565, 6.38902}},
      {"LUPA", "KIT LUPA", "LE", Attach::Parent, {0, 0, 0}, {-19.8687, 2.6444, 126.53}},
      {"RUPA", "KIT RUPA", "RE", Attach::Parent, {0, 0, 0}, {19.8672, 2.6444, 126.53}},
      {"LELB", "lateral epicondyle", "LE", Attach::Parent, {0, 0, 0}, {-22, -8, 0}},
      {"RELB", "lateral epicondyle", "RE", Attach::Parent, {0, 0, 0}, {22, -8, 0}},
      {"LFRM", "forearm, lateral", "LE", Attach::Self, {0, 0, 0}, {-20, -8, -90}},
      {"RFRM", "forearm, lateral", "RE", Attach::Self, {0, 0, 0}, {20, -8, -90}},
      {"LWRA", "KIT LWTS (thumb side)", "LW", Attach::Parent, {0, 0, 0}, {-2.49895, 14.3563, 0.167504}},
      {"LWRB", "KIT LWPS (pinky side)", "LW", Attach::Parent, {0, 0, 0}, {-2.49894, -15.9993, 0.167504}},
      {"RWRA", "KIT RWTS (thumb side)", "RW", Attach::Parent, {0, 0, 0}, {2.31349, 14.3563, 0.167504}},
      {"RWRB", "KIT RWPS (pinky side)", "RW", Attach::Parent, {0, 0, 0}, {2.31349, -15.9993, 0.167504}},
      {"LFIN", "back of the hand, knuckles", "LW", Attach::Self, {0, 0, 0}, {-12, 0, -62}},
      {"RFIN", "back of the hand, knuckles", "RW", Attach::Self, {0, 0, 0}, {12, 0, -62}},
      {"LFWT", "KIT LASI", "LH", Attach::Parent, {0, 0, 0}, {-15.7722, 43.9811, 34.9948}},
      {"RFWT", "KIT RASI", "RH", Attach::Parent, {0, 0, 0}, {15.77, 43.9811, 34.9948}},
      {"LBWT", "KIT LPSI", "LH", Attach::Parent, {0, 0, 0}, {24.5, -60, 34.9948}},
      {"RBWT", "KIT RPSI", "RH", Attach::Parent, {0, 0, 0}, {-24.5, -60, 34.9948}},
      {"LTHI", "KIT LTHI", "LK", Attach::Parent, {0, 0, 0}, {-32.78, 5.71972e-05, 61.28}},
      {"RTHI", "KIT RTHI", "RK", Attach::Parent, {0, 0, 0}, {39.81, 4.6559e-05, 140.46}},
      {"LKNE", "KIT LKNE", "LK", Attach::Parent, {0, 0, 0}, {-26.7885, 3.33725e-08, 1.58173}},
      {"RKNE", "KIT RKNE", "RK", Attach::Parent, {0, 0, 0}, {26.793, 3.33733e-08, 1.58173}},
      {"LSHN", "shin, front", "LK", Attach::Self, {0, 0, 0}, {-10, 35, -120}},
      {"RSHN", "shin, front", "RK", Attach::Self, {0, 0, 0}, {10, 35, -120}},
      {"LANK", "KIT LANK", "LA", Attach::Self, {0, 0, 0}, {-22.9033, 4.86361e-07, -18.2531}},
      {"RANK", "KIT RANK", "RA", Attach::Self, {0, 0, 0}, {22.9, -4.19614e-07, -18.25}},
      {"LHEE", "KIT LHEE", "LA", Attach::Self, {0, 0, 0}, {0.458916, -33.2631, -15.4982}},
      {"RHEE", "KIT RHEE", "RA", Attach::Self, {0, 0, 0}, {-0.460001, -33.2618, -15.4999}},
      {"LTOE", "KIT LTOE", "LA", Attach::Self, {-8.2, 77.5, -33.1}, {14.1863, 33.7441, -2.44184}},
      {"RTOE", "KIT RTOE", "RA", Attach::Self, {9.4, 77.5, -33.0922}, {-15.3868, 33.7525, -2.49873}},
      {"LMT5", "KIT LMT5", "LA", Attach::Self, {0.6, 23.8, -18.7}, {-36.2073, 42.4769, -12.7363}},
      {"RMT5", "KIT RMT5", "RA", Attach::Self, {0.6, 23.8, -18.7}, {35.0239, 42.6533, -12.7853}},
  };
  return markers;
}

void addMmmMarkerSites(std::vector<BodyDesc>& bodies, double height_m) {
  auto find = [&](const std::string& name) -> int {
    for (size_t i = 0; i < bodies.size(); ++i)
      if (bodies[i].name == name) return static_cast<int>(i);
    throw std::invalid_argument("MMM markers: no body '" + name + "'");
  };
  const double scale = height_m / 1000.0;
  auto add = [&](const MarkerDef& m, const std::string& prefix, const Eigen::Vector4d& rgba) {
    const int ref = find(m.ref_body);
    const BodyDesc& rb = bodies[static_cast<size_t>(ref)];
    int carrier = ref;
    // Bodies are world-aligned in the zero pose, so offsets add without rotation.
    Eigen::Vector3d pos = (m.extra_mm + m.offset_mm) * scale;
    if (m.attach == Attach::Parent) {
      if (rb.parent < 0) throw std::invalid_argument("MMM markers: body '" + m.ref_body + "' has no parent");
      carrier = rb.parent;
      pos += rb.pos;
    }
    bodies[static_cast<size_t>(carrier)].sites.push_back(detail::site(prefix + m.label, detail::snap(pos), SiteKind::Marker, 0.008, rgba));
  };
  for (const MarkerDef& m : kitMarkers()) add(m, "kit_", {0.9, 0.1, 0.9, 1});
  for (const MarkerDef& m : cmuMarkers()) add(m, "cmu_", {0.1, 0.6, 0.9, 1});
}

}  // namespace mmmsim::models
