#include "mmmsim/models/mjcf_writer.hpp"

#include <tinyxml2.h>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::models {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr double kLockedHalfWidth = 1e-6;  // [rad] or [m]

std::string num(double v) { return formatNumber(v == 0.0 ? 0.0 : v); }  // no "-0"

template <typename Vec>
std::string vec(const Vec& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += num(v[i]);
  }
  return s;
}

std::string quat(const Eigen::Quaterniond& q) { return vec(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())); }

bool isIdentity(const Eigen::Quaterniond& q) { return q.w() == 1.0 && q.x() == 0.0 && q.y() == 0.0 && q.z() == 0.0; }

void setPose(XMLElement* e, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q) {
  if (!pos.isZero(0)) e->SetAttribute("pos", vec(pos).c_str());
  if (!isIdentity(q)) e->SetAttribute("quat", quat(q).c_str());
}

const char* geomTypeName(GeomType t) {
  switch (t) {
    case GeomType::Sphere: return "sphere";
    case GeomType::Capsule: return "capsule";
    case GeomType::Cylinder: return "cylinder";
    case GeomType::Box: return "box";
    case GeomType::Ellipsoid: return "ellipsoid";
  }
  return "sphere";
}

void writeGeom(XMLDocument& doc, XMLElement* parent, const GeomDesc& g) {
  XMLElement* e = doc.NewElement("geom");
  if (!g.name.empty()) e->SetAttribute("name", g.name.c_str());
  e->SetAttribute("type", geomTypeName(g.type));
  if (g.fromto) {
    e->SetAttribute("fromto", (vec((*g.fromto)[0]) + " " + vec((*g.fromto)[1])).c_str());
    e->SetAttribute("size", num(g.size[0]).c_str());
  } else {
    switch (g.type) {
      case GeomType::Sphere: e->SetAttribute("size", num(g.size[0]).c_str()); break;
      case GeomType::Capsule:
      case GeomType::Cylinder: e->SetAttribute("size", vec(g.size.head<2>()).c_str()); break;
      default: e->SetAttribute("size", vec(g.size).c_str());
    }
    setPose(e, g.pos, g.quat);
  }
  if (g.role == GeomRole::Visual) {
    e->SetAttribute("contype", 0);
    e->SetAttribute("conaffinity", 0);
    e->SetAttribute("group", 1);
  } else {
    if (g.contype != 1) e->SetAttribute("contype", g.contype);
    if (g.conaffinity != 1) e->SetAttribute("conaffinity", g.conaffinity);
  }
  e->SetAttribute("rgba", vec(g.rgba).c_str());
  parent->InsertEndChild(e);
}

void writeBody(XMLDocument& doc, XMLElement* parent, const ModelDescription& d, int index,
               const std::vector<std::vector<int>>& children) {
  const BodyDesc& b = d.body(index);
  XMLElement* e = doc.NewElement("body");
  e->SetAttribute("name", b.name.c_str());
  setPose(e, b.pos, b.quat);
  if (b.mass > 0) {
    XMLElement* in = doc.NewElement("inertial");
    in->SetAttribute("pos", vec(b.com).c_str());
    in->SetAttribute("mass", num(b.mass).c_str());
    in->SetAttribute("diaginertia", vec(b.inertia).c_str());
    e->InsertEndChild(in);
  }
  for (const JointDesc& j : b.joints) {
    XMLElement* je = doc.NewElement("joint");
    je->SetAttribute("name", j.name.c_str());
    je->SetAttribute("type", j.type == JointType::Hinge ? "hinge" : "slide");
    if (!j.pos.isZero(0)) je->SetAttribute("pos", vec(j.pos).c_str());
    je->SetAttribute("axis", vec(j.axis).c_str());
    if (j.limited) {
      // MuJoCo 2.2.2 rejects lo = hi; a locked joint (KIT's 0..0) gets ±kLockedHalfWidth.
      const bool locked = j.range_lo == j.range_hi;
      const double lo = locked ? j.range_lo - kLockedHalfWidth : j.range_lo, hi = locked ? j.range_hi + kLockedHalfWidth : j.range_hi;
      je->SetAttribute("range", (num(lo) + " " + num(hi)).c_str());
    }
    if (j.damping != 0) je->SetAttribute("damping", num(j.damping).c_str());
    if (j.armature != 0) je->SetAttribute("armature", num(j.armature).c_str());
    e->InsertEndChild(je);
  }
  for (const GeomDesc& g : b.geoms) writeGeom(doc, e, g);
  for (const SiteDesc& s : b.sites) {
    XMLElement* se = doc.NewElement("site");
    se->SetAttribute("name", s.name.c_str());
    setPose(se, s.pos, s.quat);
    se->SetAttribute("size", num(s.radius).c_str());
    se->SetAttribute("group", static_cast<int>(s.kind));
    se->SetAttribute("rgba", vec(s.rgba).c_str());
    e->InsertEndChild(se);
  }
  for (const CameraDesc& c : b.cameras) {
    XMLElement* ce = doc.NewElement("camera");
    ce->SetAttribute("name", c.name.c_str());
    setPose(ce, c.pos, c.quat);
    ce->SetAttribute("fovy", num(c.fovy_deg).c_str());
    e->InsertEndChild(ce);
  }
  for (int c : children[static_cast<size_t>(index)]) writeBody(doc, e, d, c, children);
  parent->InsertEndChild(e);
}

}  // namespace

std::string writeMjcf(const ModelDescription& d) {
  XMLDocument doc;
  XMLElement* root = doc.NewElement("mujoco");
  root->SetAttribute("model", d.name().c_str());
  doc.InsertEndChild(root);
  if (!d.spec().comment.empty()) root->InsertEndChild(doc.NewComment((" " + d.spec().comment + " ").c_str()));
  XMLElement* compiler = doc.NewElement("compiler");
  compiler->SetAttribute("angle", "radian");
  compiler->SetAttribute("autolimits", "true");
  compiler->SetAttribute("inertiafromgeom", "false");
  root->InsertEndChild(compiler);
  XMLElement* option = doc.NewElement("option");
  option->SetAttribute("timestep", num(d.spec().timestep_s).c_str());
  option->SetAttribute("gravity", vec(d.spec().gravity).c_str());
  root->InsertEndChild(option);
  {
    // Sized to the model unless the spec says otherwise: room in the contact list for every contact
    // a pose can make (8 per collision geom, as box–box pairs give; the rule of sim's contact
    // tuning), and constraint rows for a quarter of those at 4 rows each (condim 3, pyramidal)
    // plus both limits of every joint. MuJoCo warns if a simulation ever needs more.
    int collision_geoms = 0;
    for (int i = 0; i < d.bodyCount(); ++i)
      for (const GeomDesc& g : d.body(i).geoms) collision_geoms += g.role == GeomRole::Collision;
    const int nconmax = d.spec().nconmax > 0 ? d.spec().nconmax : 8 * collision_geoms + 64;
    const int njmax = d.spec().njmax > 0 ? d.spec().njmax : nconmax + 2 * d.dof();
    XMLElement* size = doc.NewElement("size");
    size->SetAttribute("nconmax", nconmax);
    size->SetAttribute("njmax", njmax);
    root->InsertEndChild(size);
  }

  std::vector<std::vector<int>> children(static_cast<size_t>(d.bodyCount()));
  std::vector<int> roots;
  for (int i = 0; i < d.bodyCount(); ++i) (d.body(i).parent < 0 ? roots : children[static_cast<size_t>(d.body(i).parent)]).push_back(i);
  XMLElement* world = doc.NewElement("worldbody");
  root->InsertEndChild(world);
  for (int r : roots) writeBody(doc, world, d, r, children);

  if (!d.excludes().empty()) {
    XMLElement* contact = doc.NewElement("contact");
    for (const ContactExclude& x : d.excludes()) {
      if (!x.reason.empty()) contact->InsertEndChild(doc.NewComment((" " + x.reason + " ").c_str()));
      XMLElement* ex = doc.NewElement("exclude");
      ex->SetAttribute("body1", x.body1.c_str());
      ex->SetAttribute("body2", x.body2.c_str());
      contact->InsertEndChild(ex);
    }
    root->InsertEndChild(contact);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void writeMjcfFile(const std::filesystem::path& path, const ModelDescription& description) {
  writeFileAtomically(path, writeMjcf(description));
}

}  // namespace mmmsim::models
