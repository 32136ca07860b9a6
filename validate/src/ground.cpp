#include "mmmsim/validate/ground.hpp"

#include <set>

#include "mmmsim/core/error.hpp"

namespace mmmsim::validate {
namespace {

int requireId(const mjModel& m, mjtObj type, const std::string& name, const std::string& what, const std::string& source) {
  const int id = mj_name2id(&m, type, name.c_str());
  if (id < 0) throw InputError(source + ": " + what + " '" + name + "' is not in the model");
  return id;
}

}  // namespace

GroundSetup groundSetupFor(const mjModel& m, const models::RobotDefinition& def) {
  const std::string& src = def.source;
  GroundSetup g;
  g.thresholds = def.ground;
  g.dynamics = def.dynamics;
  if (mj_name2id(&m, mjOBJ_GEOM, def.floor_geom.c_str()) < 0 && !def.mjcf_hint.empty())
    throw InputError(src + ": floor.geom '" + def.floor_geom + "' is not in the model (--robot-mjcf: the " + def.mjcf_hint + ")");
  g.floor_geom = requireId(m, mjOBJ_GEOM, def.floor_geom, "floor.geom", src);
  if (m.geom_type[g.floor_geom] != mjGEOM_PLANE || m.geom_bodyid[g.floor_geom] != 0)
    throw InputError(src + ": floor.geom '" + def.floor_geom + "' must be a plane of the world body");
  for (const models::FootDefinition& f : def.feet) {
    GroundFoot foot{f.name, requireId(m, mjOBJ_SITE, f.site, "feet." + f.name + ".site", src), {}};
    const int body = requireId(m, mjOBJ_BODY, f.body, "feet." + f.name + ".body", src);
    if (m.site_bodyid[foot.site] != body) throw InputError(src + ": feet." + f.name + ".site '" + f.site + "' is not on body '" + f.body + "'");
    for (const std::string& name : f.geoms) {
      const int id = requireId(m, mjOBJ_GEOM, name, "feet." + f.name + ".geoms", src);
      if (m.geom_bodyid[id] != body) throw InputError(src + ": feet." + f.name + ".geoms '" + name + "' is not on body '" + f.body + "'");
      foot.geoms.push_back(id);
    }
    g.feet.push_back(std::move(foot));
  }
  // The geoms that can touch anything: by contype/conaffinity or named in an explicit <pair>
  // (G1 has contype = conaffinity = 0 everywhere and lists its pairs).
  std::set<int> colliding;
  for (int i = 0; i < m.ngeom; ++i)
    if (m.geom_contype[i] || m.geom_conaffinity[i]) colliding.insert(i);
  for (int p = 0; p < m.npair; ++p) colliding.insert({m.pair_geom1[p], m.pair_geom2[p]});
  for (int i : colliding)
    if (m.geom_bodyid[i] != 0) g.robot_geoms.push_back(i);
  return g;
}

}  // namespace mmmsim::validate
