// Left/right mirror of MMM motions (see mmm_mirror.hpp).
#include "mmmsim/recognition/mmm_mirror.hpp"

#include <stdexcept>
#include <vector>

#include "mmmsim/core/error.hpp"

namespace mmmsim::recognition {
namespace {

struct MirrorMap {
  std::vector<int> source;     // per component: where its mirrored value comes from
  std::vector<double> sign;    // and its sign
};

// Worked out once from the layout's names: a joint "L…" exchanges with "R…" (except the root
// "RT"), an x component (flexion; the translation's x is the lateral one) keeps its sign unless
// it is a translation, z and y components flip.
const MirrorMap& mirrorMap() {
  static const MirrorMap map = [] {
    const JointLayout& layout = *mmmLayout();
    MirrorMap m;
    m.source.resize(static_cast<size_t>(layout.dof()));
    m.sign.resize(static_cast<size_t>(layout.dof()));
    for (const JointSpec& joint : layout.joints()) {
      const bool sided = (joint.name[0] == 'L' || joint.name[0] == 'R') && joint.name != "RT";
      const JointSpec* partner = &joint;
      if (sided) {
        std::string partner_name = joint.name;
        partner_name[0] = joint.name[0] == 'L' ? 'R' : 'L';
        partner = layout.find(partner_name);
        if (!partner || partner->dof() != joint.dof()) throw std::logic_error("mirrorMmm: no partner for joint " + joint.name);
      }
      for (int c = 0; c < joint.dof(); ++c) {
        const std::string& component = joint.components[static_cast<size_t>(c)];
        const char axis = component[component.size() - std::string("_joint").size() - 1];
        const bool flip = joint.kind == JointKind::Translation ? axis == 'x' : axis != 'x';
        m.source[static_cast<size_t>(joint.offset + c)] = partner->offset + c;
        m.sign[static_cast<size_t>(joint.offset + c)] = flip ? -1.0 : 1.0;
      }
    }
    return m;
  }();
  return map;
}

}  // namespace

void mirrorMmmFrame(const double* mmm, double* out) {
  const MirrorMap& m = mirrorMap();
  for (size_t i = 0; i < m.source.size(); ++i) out[i] = m.sign[i] * mmm[m.source[i]];
}

Motion mirrorMmm(const Motion& mmm) {
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name() || mmm.dof() != mmmLayout()->dof())
    throw InputError("mirrorMmm: the motion is not in the MMM layout");
  Motion out = mmm;
  for (int i = 0; i < mmm.frameCount(); ++i) mirrorMmmFrame(mmm.frames.row(i).data(), out.frames.row(i).data());
  return out;
}

}  // namespace mmmsim::recognition
