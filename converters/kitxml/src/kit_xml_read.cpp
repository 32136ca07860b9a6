// Reading KIT legacy MMM XML with tinyxml2 (DOM; line numbers from tinyxml2's parser).
#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <set>

#include "mmmsim/converters/kit_xml.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::converters {
namespace {

using tinyxml2::XMLElement;

// Concatenation without `"literal" + std::string` (GCC 12 warns falsely about it, -Wrestrict).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(std::string_view(parts)), ...);
  return s;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

struct Context {
  const std::string& source;
  [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(source, line, 0, message); }
};

const XMLElement& child(const Context& cx, const XMLElement& parent, const char* name) {
  const XMLElement* e = parent.FirstChildElement(name);
  if (!e) cx.fail(parent.GetLineNum(), cat("<", parent.Name(), "> has no <", name, "> element"));
  return *e;
}

// Whitespace-separated numbers of an element's text into out[0..count); anything else fails with
// the element's line and what was expected.
void readNumbers(const Context& cx, const XMLElement& e, double* out, int count, const std::string& what) {
  const char* text = e.GetText();
  const char* p = text ? text : "";
  const char* end = p + std::strlen(p);
  int n = 0;
  while (true) {
    while (p < end && isSpace(*p)) ++p;
    if (p == end) break;
    const char* token_end = p;
    while (token_end < end && !isSpace(*token_end)) ++token_end;
    const std::string_view token(p, static_cast<size_t>(token_end - p));
    if (n == count)
      cx.fail(e.GetLineNum(), cat("<", e.Name(), "> has more than the ", std::to_string(count), " values expected (", what, ")"));
    const std::string_view number = token.size() > 1 && token[0] == '+' ? token.substr(1) : token;
    double v = 0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), v);
    if (ec != std::errc() || ptr != number.data() + number.size())
      cx.fail(e.GetLineNum(), cat("<", e.Name(), "> value ", std::to_string(n + 1), ": expected a number, found '", token.substr(0, 40), "'"));
    if (!std::isfinite(v))
      cx.fail(e.GetLineNum(), cat("<", e.Name(), "> value ", std::to_string(n + 1), " is not finite ('", token.substr(0, 40), "')"));
    out[n++] = v;
    p = token_end;
  }
  if (n != count)
    cx.fail(e.GetLineNum(), cat("<", e.Name(), "> has ", std::to_string(n), " values, expected ", std::to_string(count), " (", what, ")"));
}

double readScalar(const Context& cx, const XMLElement& e, const std::string& what) {
  double v = 0;
  readNumbers(cx, e, &v, 1, what);
  return v;
}

std::string textOf(const XMLElement& e) {
  const char* t = e.GetText();
  std::string s = t ? t : "";
  size_t b = 0, n = s.size();
  while (b < n && isSpace(s[b])) ++b;
  while (n > b && isSpace(s[n - 1])) --n;
  return s.substr(b, n - b);
}

void readJointOrder(const Context& cx, const XMLElement& order, KitMotion& m) {
  std::set<std::string> seen;
  for (const XMLElement* j = order.FirstChildElement(); j; j = j->NextSiblingElement()) {
    if (std::strcmp(j->Name(), "Joint") != 0) cx.fail(j->GetLineNum(), std::string("unexpected <") + j->Name() + "> in <JointOrder>");
    const char* name = j->Attribute("name");
    if (!name || !*name) cx.fail(j->GetLineNum(), "<Joint> without a name attribute");
    if (!isKitModelJoint(name)) cx.fail(j->GetLineNum(), std::string("unknown joint '") + name + "' (not a joint of KIT's MMM reference model)");
    if (!seen.insert(name).second) cx.fail(j->GetLineNum(), std::string("joint '") + name + "' listed twice in <JointOrder>");
    m.joint_order.emplace_back(name);
  }
}

void readFrames(const Context& cx, const XMLElement& frames_el, KitMotion& m) {
  std::vector<const XMLElement*> frames;
  for (const XMLElement* f = frames_el.FirstChildElement(); f; f = f->NextSiblingElement()) {
    if (std::strcmp(f->Name(), "MotionFrame") != 0) cx.fail(f->GetLineNum(), std::string("unexpected <") + f->Name() + "> in <MotionFrames>");
    frames.push_back(f);
  }
  if (frames.empty()) cx.fail(frames_el.GetLineNum(), "<MotionFrames> holds no <MotionFrame>");
  const int n = static_cast<int>(frames.size()), joints = m.jointCount();
  m.timesteps_s.resize(n);
  m.root_position_mm.resize(n, 3);
  m.root_rotation_rad.resize(n, 3);
  m.joint_position_rad.resize(n, joints);
  const bool velocity = frames[0]->FirstChildElement("JointVelocity") != nullptr;
  const bool acceleration = frames[0]->FirstChildElement("JointAcceleration") != nullptr;
  m.joint_velocity.resize(velocity ? n : 0, joints);
  m.joint_acceleration.resize(acceleration ? n : 0, joints);
  const std::string joint_what = std::to_string(joints) + " joints in <JointOrder>";
  for (int i = 0; i < n; ++i) {
    const XMLElement& f = *frames[i];
    const std::string frame = "frame " + std::to_string(i);
    m.timesteps_s[i] = readScalar(cx, child(cx, f, "Timestep"), "the time in seconds");
    if (i > 0 && !(m.timesteps_s[i] > m.timesteps_s[i - 1]))
      cx.fail(child(cx, f, "Timestep").GetLineNum(), "timestep " + formatNumber(m.timesteps_s[i]) + " s of " + frame +
                                                         " is not after " + formatNumber(m.timesteps_s[i - 1]) + " s (timesteps must increase)");
    readNumbers(cx, child(cx, f, "RootPosition"), m.root_position_mm.row(i).data(), 3, "x y z in mm");
    readNumbers(cx, child(cx, f, "RootRotation"), m.root_rotation_rad.row(i).data(), 3, "roll pitch yaw in rad");
    readNumbers(cx, child(cx, f, "JointPosition"), m.joint_position_rad.row(i).data(), joints, joint_what);
    const XMLElement* v = f.FirstChildElement("JointVelocity");
    const XMLElement* a = f.FirstChildElement("JointAcceleration");
    if ((v != nullptr) != velocity)
      cx.fail(f.GetLineNum(), frame + (velocity ? " lacks the <JointVelocity> of frame 0" : " has a <JointVelocity> that frame 0 lacks"));
    if ((a != nullptr) != acceleration)
      cx.fail(f.GetLineNum(), frame + (acceleration ? " lacks the <JointAcceleration> of frame 0" : " has a <JointAcceleration> that frame 0 lacks"));
    if (v) readNumbers(cx, *v, m.joint_velocity.row(i).data(), joints, joint_what);
    if (a) readNumbers(cx, *a, m.joint_acceleration.row(i).data(), joints, joint_what);
  }
}

}  // namespace

KitMotion parseKitXml(std::string_view text, const std::string& source, const std::string& motion_name) {
  const Context cx{source};
  if (text.empty()) cx.fail(0, "empty file (expected a KIT MMM XML document)");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    cx.fail(doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorName() + (doc.ErrorStr() ? std::string(" (") + doc.ErrorStr() + ")" : ""));
  const XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "MMM") != 0)
    cx.fail(root ? root->GetLineNum() : 0, std::string("expected the root element <MMM>, found <") + (root ? root->Name() : "") + ">");
  if (const char* version = root->Attribute("version"))
    cx.fail(root->GetLineNum(), std::string("MMM format version ") + version + " is not supported (only the legacy format without a version)");
  const XMLElement* chosen = nullptr;
  KitMotion m;
  for (const XMLElement* e = root->FirstChildElement("Motion"); e; e = e->NextSiblingElement("Motion")) {
    const char* name = e->Attribute("name");
    const std::string n = name ? name : "";
    if (!chosen && (motion_name.empty() || n == motion_name))
      chosen = e;
    else
      m.other_motions.push_back(n);
  }
  if (!chosen)
    cx.fail(root->GetLineNum(), motion_name.empty() ? std::string("<MMM> holds no <Motion>") : "no <Motion name='" + motion_name + "'>");
  const XMLElement& motion = *chosen;
  m.name = motion.Attribute("name") ? motion.Attribute("name") : "";
  if (const XMLElement* model = motion.FirstChildElement("Model"))
    if (const XMLElement* file = model->FirstChildElement("File")) m.model_file = textOf(*file);
  if (const XMLElement* config = motion.FirstChildElement("ModelProcessorConfig")) {
    m.processor_type = config->Attribute("type") ? config->Attribute("type") : "";
    if (const XMLElement* h = config->FirstChildElement("Height")) m.height_m = readScalar(cx, *h, "body height in m");
    if (const XMLElement* w = config->FirstChildElement("Mass")) m.mass_kg = readScalar(cx, *w, "body mass in kg");
    if (m.height_m && !(*m.height_m > 0)) cx.fail(config->GetLineNum(), "body height must be positive");
    if (m.mass_kg && !(*m.mass_kg > 0)) cx.fail(config->GetLineNum(), "body mass must be positive");
  }
  if (const XMLElement* comments = motion.FirstChildElement("Comments"))
    for (const XMLElement* t = comments->FirstChildElement("text"); t; t = t->NextSiblingElement("text")) m.comments.push_back(textOf(*t));
  readJointOrder(cx, child(cx, motion, "JointOrder"), m);
  readFrames(cx, child(cx, motion, "MotionFrames"), m);
  return m;
}

KitMotion readKitXml(const std::filesystem::path& path, const std::string& motion_name) {
  return parseKitXml(readWholeFile(path), path.string(), motion_name);
}

bool isKitModelJoint(std::string_view name) {
  static const std::set<std::string, std::less<>> named = [] {
    std::set<std::string, std::less<>> s;
    for (const char* body : {"BLN", "BP", "BT", "BUN", "LSC", "LS", "RSC", "RS", "LH", "LA", "RH", "RA"})
      for (const char* axis : {"x", "y", "z"}) s.insert(std::string(body) + axis + "_joint");
    for (const char* j : {"LEx", "LEz", "REx", "REz", "LWx", "LWy", "RWx", "RWy", "LKx", "RKx", "LFx", "RFx", "LMrot", "RMrot",
                          "LeftEyeSegmentX", "LeftEyeSegmentY", "RightEyeSegmentX", "RightEyeSegmentY"})
      s.insert(std::string(j) + "_joint");
    // Fingers: <Side>FingerJoint<finger><segment><axis>_joint, 22 per hand (mmm.xml).
    for (const char* side : {"Left", "Right"})
      for (const char* f : {"11y", "11z", "12y", "13y", "21x", "21y", "22y", "23y", "31x", "31y", "32y", "33y", "40y", "41x",
                            "41y", "42y", "43y", "50y", "51x", "51y", "52y", "53y"})
        s.insert(std::string(side) + "FingerJoint" + f + "_joint");
    return s;
  }();
  return named.find(name) != named.end();
}

}  // namespace mmmsim::converters
