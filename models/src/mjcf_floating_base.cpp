#include "mmmsim/models/mjcf_floating_base.hpp"

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <array>
#include <cstring>
#include <fmt/format.h>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/robot_definition.hpp"

namespace mmmsim::models {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

void loadXml(XMLDocument& doc, const fs::path& path) {
  if (doc.LoadFile(path.string().c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(path.string() + ": cannot read the MJCF file (" + std::string(doc.ErrorStr() ? doc.ErrorStr() : "unknown error") + ")");
  const XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "mujoco") != 0) throw InputError(path.string() + ": not an MJCF file (the root element is not <mujoco>)");
}

/// Replaces every <include file> below `parent` by the children of the included file's <mujoco>,
/// which are then expanded in turn. MuJoCo resolves include paths against the main file's
/// directory. `budget` bounds the number of includes (a file that includes itself).
void expandIncludes(XMLDocument& doc, XMLElement* parent, const fs::path& main_dir, int& budget) {
  XMLElement* e = parent->FirstChildElement();
  while (e) {
    if (std::strcmp(e->Name(), "include") != 0) {
      expandIncludes(doc, e, main_dir, budget);
      e = e->NextSiblingElement();
      continue;
    }
    if (--budget < 0) throw InputError(main_dir.string() + ": more than 256 <include>s (does a file include itself?)");
    const char* file = e->Attribute("file");
    if (!file || !*file) throw InputError(main_dir.string() + ": <include> without a file attribute");
    const fs::path inc = fs::path(file).is_absolute() ? fs::path(file) : main_dir / file;
    XMLDocument included;
    loadXml(included, inc);
    XMLNode* after = e;
    for (const XMLElement* c = included.RootElement()->FirstChildElement(); c; c = c->NextSiblingElement())
      after = parent->InsertAfterChild(after, c->DeepClone(&doc));
    XMLElement* next = e->NextSiblingElement();  // the first copy (or what followed the include)
    parent->DeleteChild(e);
    e = next;
  }
}

void collect(XMLElement* e, const char* name, std::vector<XMLElement*>& out) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), name) == 0) out.push_back(c);
    collect(c, name, out);
  }
}

/// Mesh and texture files are found relative to these directories (relative ones to the main
/// file's, as MuJoCo does); made absolute in every <compiler>, and set on the first when none
/// names them, so that the text compiles from memory.
void absoluteAssetDirs(XMLDocument& doc, const fs::path& main_dir) {
  XMLElement* root = doc.RootElement();
  std::vector<XMLElement*> compilers;
  collect(root, "compiler", compilers);
  if (compilers.empty()) compilers.push_back(root->InsertFirstChild(doc.NewElement("compiler"))->ToElement());
  for (const char* key : {"meshdir", "texturedir"}) {
    bool given = false;
    for (XMLElement* c : compilers) {
      const char* v = c->Attribute(key);
      if (!v || !*v) continue;
      given = true;
      const fs::path dir = fs::path(v).is_absolute() ? fs::path(v) : main_dir / v;
      c->SetAttribute(key, (dir.lexically_normal() / "").string().c_str());
    }
    if (!given) compilers.front()->SetAttribute(key, (main_dir.lexically_normal() / "").string().c_str());
  }
}

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    if (!s.empty()) s += ' ';
    s += fmt::format("{}", x);  // shortest round-trip form
  }
  return s;
}

}  // namespace

std::string mjcfWithFloatingBaseJoints(const fs::path& path, const FloatingBaseRewrite& rw) {
  XMLDocument doc;
  loadXml(doc, path);
  const fs::path main_dir = fs::absolute(path).parent_path();
  int include_budget = 256;
  expandIncludes(doc, doc.RootElement(), main_dir, include_budget);
  absoluteAssetDirs(doc, main_dir);

  std::vector<XMLElement*> joints, freejoints;
  collect(doc.RootElement(), "joint", joints);
  collect(doc.RootElement(), "freejoint", freejoints);
  const auto& columns = floatingBaseColumns();
  XMLElement* free = nullptr;
  for (XMLElement* j : joints) {
    const char* name = j->Attribute("name");
    for (const std::string& c : columns)
      if (name && c == name) throw InputError(path.string() + ": the model already has a joint named '" + c + "' (a floating-base column)");
    if (name && rw.free_joint == name) {
      const char* type = j->Attribute("type");
      if (!type || std::strcmp(type, "free") != 0) throw InputError(path.string() + ": joint '" + rw.free_joint + "' is not a free joint");
      free = j;
    }
  }
  for (XMLElement* j : freejoints)
    if (const char* name = j->Attribute("name"); name && rw.free_joint == name) free = j;
  if (!free) throw InputError(path.string() + ": the model has no free joint named '" + rw.free_joint + "'");
  XMLElement* body = free->Parent()->ToElement();
  if (!body || std::strcmp(body->Name(), "body") != 0) throw InputError(path.string() + ": free joint '" + rw.free_joint + "' is not in a body");
  for (XMLElement* c = body->FirstChildElement(); c; c = c->NextSiblingElement())
    if (c != free && (std::strcmp(c->Name(), "joint") == 0 || std::strcmp(c->Name(), "freejoint") == 0))
      throw InputError(path.string() + ": the base body of '" + rw.free_joint + "' has other joints besides it");

  // Six scalar joints where the free joint was, in this order: MuJoCo composes a body's joints
  // in the order listed, so slides along the world axes, then Rz(yaw)·Ry(pitch)·Rx(roll).
  static const std::array<const char*, 6> kAxis{"1 0 0", "0 1 0", "0 0 1", "0 0 1", "0 1 0", "1 0 0"};
  XMLNode* after = free;
  for (int i = 0; i < 6; ++i) {
    XMLElement* j = doc.NewElement("joint");
    j->SetAttribute("name", columns[static_cast<size_t>(i)].c_str());
    j->SetAttribute("type", i < 3 ? "slide" : "hinge");
    j->SetAttribute("axis", kAxis[static_cast<size_t>(i)]);
    j->SetAttribute("pos", "0 0 0");
    j->SetAttribute("ref", "0");
    j->SetAttribute("limited", "false");
    // <freejoint> takes no joint defaults; neither do its six replacements (no friction, damping, …).
    for (const char* zero : {"armature", "damping", "frictionloss", "stiffness"}) j->SetAttribute(zero, "0");
    after = body->InsertAfterChild(after, j);
  }
  body->DeleteChild(free);
  // The free joint's qpos was the body's pose; now the joints carry all of it.
  body->SetAttribute("pos", "0 0 0");
  for (const char* a : {"quat", "axisangle", "euler", "xyaxes", "zaxis"}) body->DeleteAttribute(a);

  std::vector<XMLElement*> keys;
  collect(doc.RootElement(), "key", keys);
  for (size_t k = 0; k < keys.size() && k < rw.key_qpos.size(); ++k) {
    const std::vector<double>& q = rw.key_qpos[k];
    const size_t adr = static_cast<size_t>(rw.free_qpos_adr);
    if (q.size() < adr + 7) throw InputError(path.string() + ": keyframe " + std::to_string(k) + " has too few qpos values");
    const Eigen::Quaterniond quat(q[adr + 3], q[adr + 4], q[adr + 5], q[adr + 6]);  // MuJoCo: w x y z
    const Eigen::Vector3d ypr = decomposeEuler(EulerSequence{{Axis::Z, Axis::Y, Axis::X}}, quat.normalized().toRotationMatrix()).solution[0];
    std::vector<double> out(q.begin(), q.begin() + static_cast<long>(adr));
    out.insert(out.end(), {q[adr], q[adr + 1], q[adr + 2], ypr[0], ypr[1], ypr[2]});
    out.insert(out.end(), q.begin() + static_cast<long>(adr + 7), q.end());
    keys[k]->SetAttribute("qpos", numbers(out).c_str());
  }

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace mmmsim::models
