// Adds world dressing to writer-produced MJCF (see scene_decoration.hpp).
#include "mmmsim/render/scene_decoration.hpp"

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <map>
#include <stdexcept>

#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::render {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string num(double v) { return formatNumber(v == 0.0 ? 0.0 : v); }
template <typename V>
std::string vec(const V& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += num(v[i]);
  }
  return s;
}

XMLElement* childOrNew(XMLDocument& doc, XMLElement* parent, const char* name, bool at_front = false) {
  if (XMLElement* e = parent->FirstChildElement(name)) return e;
  XMLElement* e = doc.NewElement(name);
  if (at_front) {
    // after <compiler>/<option> so the file stays readable
    XMLElement* after = parent->FirstChildElement("option");
    if (!after) after = parent->FirstChildElement("compiler");
    if (after) parent->InsertAfterChild(after, e);
    else parent->InsertFirstChild(e);
  } else {
    parent->InsertEndChild(e);
  }
  return e;
}

void collectGeoms(XMLElement* e, std::map<std::string, XMLElement*>& out) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == "geom" && c->Attribute("name")) out[c->Attribute("name")] = c;
    collectGeoms(c, out);
  }
}

}  // namespace

std::string decorateMjcf(const std::string& mjcf, const SceneDecoration& deco) {
  XMLDocument doc;
  if (doc.Parse(mjcf.c_str()) != tinyxml2::XML_SUCCESS) throw std::invalid_argument("decorateMjcf: input is not XML");
  XMLElement* root = doc.FirstChildElement("mujoco");
  if (!root) throw std::invalid_argument("decorateMjcf: no <mujoco> element");
  XMLElement* world = root->FirstChildElement("worldbody");
  if (!world) throw std::invalid_argument("decorateMjcf: no <worldbody>");

  XMLElement* visual = childOrNew(doc, root, "visual", true);
  XMLElement* headlight = childOrNew(doc, visual, "headlight");
  headlight->SetAttribute("ambient", vec(Eigen::Vector3d::Constant(deco.headlight_ambient)).c_str());
  headlight->SetAttribute("diffuse", vec(Eigen::Vector3d::Constant(deco.headlight_diffuse)).c_str());
  headlight->SetAttribute("specular", vec(Eigen::Vector3d::Constant(deco.headlight_specular)).c_str());
  XMLElement* quality = childOrNew(doc, visual, "quality");
  quality->SetAttribute("shadowsize", deco.shadow_size);
  quality->SetAttribute("offsamples", 0);
  if (deco.numslices > 0) quality->SetAttribute("numslices", deco.numslices);
  if (deco.numstacks > 0) quality->SetAttribute("numstacks", deco.numstacks);

  if (!deco.textures.empty() || !deco.materials.empty()) {
    XMLElement* asset = doc.NewElement("asset");
    root->InsertAfterChild(visual, asset);
    for (const TextureSpec& t : deco.textures) {
      XMLElement* e = doc.NewElement("texture");
      e->SetAttribute("name", t.name.c_str());
      e->SetAttribute("type", t.type.c_str());
      e->SetAttribute("builtin", t.builtin.c_str());
      e->SetAttribute("rgb1", vec(t.rgb1).c_str());
      e->SetAttribute("rgb2", vec(t.rgb2).c_str());
      e->SetAttribute("width", t.size_px);
      e->SetAttribute("height", t.size_px);
      if (!t.mark.empty()) {
        e->SetAttribute("mark", t.mark.c_str());
        e->SetAttribute("markrgb", vec(t.markrgb).c_str());
        if (t.mark == "random") e->SetAttribute("random", num(t.random).c_str());
      }
      asset->InsertEndChild(e);
    }
    for (const MaterialSpec& m : deco.materials) {
      XMLElement* e = doc.NewElement("material");
      e->SetAttribute("name", m.name.c_str());
      if (!m.texture.empty()) {
        e->SetAttribute("texture", m.texture.c_str());
        e->SetAttribute("texrepeat", (num(m.texrepeat_u) + " " + num(m.texrepeat_v)).c_str());
        if (m.texuniform) e->SetAttribute("texuniform", "true");
      }
      e->SetAttribute("specular", num(m.specular).c_str());
      e->SetAttribute("shininess", num(m.shininess).c_str());
      e->SetAttribute("reflectance", num(m.reflectance).c_str());
      e->SetAttribute("rgba", vec(m.rgba).c_str());
      asset->InsertEndChild(e);
    }
  }

  // Lights and planes go first in the worldbody, in the order given.
  XMLElement* last = nullptr;
  auto insertInWorld = [&](XMLElement* e) {
    if (last) world->InsertAfterChild(last, e);
    else world->InsertFirstChild(e);
    last = e;
  };
  for (const LightSpec& l : deco.lights) {
    XMLElement* e = doc.NewElement("light");
    e->SetAttribute("directional", l.directional ? "true" : "false");
    e->SetAttribute("castshadow", l.cast_shadow ? "true" : "false");
    e->SetAttribute("pos", vec(l.pos).c_str());
    e->SetAttribute("dir", vec(l.direction.normalized()).c_str());
    e->SetAttribute("ambient", vec(Eigen::Vector3d::Constant(l.ambient)).c_str());
    e->SetAttribute("diffuse", vec(Eigen::Vector3d::Constant(l.diffuse)).c_str());
    e->SetAttribute("specular", vec(Eigen::Vector3d::Constant(l.specular)).c_str());
    insertInWorld(e);
  }
  for (const PlaneSpec& p : deco.planes) {
    XMLElement* e = doc.NewElement("geom");
    e->SetAttribute("name", p.name.c_str());
    e->SetAttribute("type", "plane");
    e->SetAttribute("pos", vec(p.pos).c_str());
    // The plane's local z is its normal; keep its local x horizontal where possible.
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), p.normal.normalized());
    e->SetAttribute("quat", vec(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z())).c_str());
    e->SetAttribute("size", (num(p.half_x) + " " + num(p.half_y) + " " + num(p.grid_spacing_m)).c_str());
    e->SetAttribute("contype", 0);
    e->SetAttribute("conaffinity", 0);
    e->SetAttribute("group", p.group);
    if (!p.material.empty()) e->SetAttribute("material", p.material.c_str());
    e->SetAttribute("rgba", vec(p.rgba).c_str());
    insertInWorld(e);
  }

  std::map<std::string, XMLElement*> geoms;
  collectGeoms(world, geoms);
  auto find = [&](const std::string& name) {
    auto it = geoms.find(name);
    if (it == geoms.end()) throw std::invalid_argument("decorateMjcf: no geom named '" + name + "'");
    return it->second;
  };
  for (const auto& [geom, material] : deco.geom_materials) find(geom)->SetAttribute("material", material.c_str());
  for (const auto& [geom, group] : deco.geom_groups) find(geom)->SetAttribute("group", group);

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

TextureSpec gradientSkyTexture(const std::string& name) {
  TextureSpec sky;
  sky.name = name;
  sky.type = "skybox";
  sky.builtin = "gradient";
  sky.rgb1 = Eigen::Vector3d(0.75, 0.82, 0.90);
  sky.rgb2 = Eigen::Vector3d(0.25, 0.28, 0.32);
  return sky;
}

TextureSpec greyCheckerTexture(const std::string& name) {
  TextureSpec floor;
  floor.name = name;
  floor.rgb1 = Eigen::Vector3d(0.55, 0.55, 0.55);
  floor.rgb2 = Eigen::Vector3d(0.45, 0.45, 0.45);
  return floor;
}

}  // namespace mmmsim::render
