#pragma once
// mj_ray across MuJoCo versions (3.5.0 added a trailing `normal` argument). In 2.2.2 planes and
// height fields are hit whatever `geomgroup` says (fixed in 2.3.6).
#include <mujoco/mujoco.h>

namespace mmmsim::render {

/// Distance along `vec` in units of |vec| to the first surface, or −1; `geomid` gets its geom.
inline mjtNum castRay(const mjModel* m, const mjData* d, const mjtNum pnt[3], const mjtNum vec[3],
                      const mjtByte* geomgroup, mjtByte flg_static, int bodyexclude, int* geomid) {
#if mjVERSION_HEADER >= 350
  return mj_ray(m, d, pnt, vec, geomgroup, flg_static, bodyexclude, geomid, nullptr);
#else
  return mj_ray(m, d, pnt, vec, geomgroup, flg_static, bodyexclude, geomid);
#endif
}

}  // namespace mmmsim::render
