#pragma once
// Offsets of the MMM joints in the 52-vector (mmmLayout()), looked up once by name.
#include "mmmsim/core/joint_layout.hpp"

namespace mmmsim::converters::detail {

struct MmmOffsets {
  int t, rt, sb, vc7, p, vt6, lsc, ls, le, lw, rsc, rs, re, rw;
  int sc(int side) const { return side == 0 ? lsc : rsc; }
  int s(int side) const { return side == 0 ? ls : rs; }
};

inline const MmmOffsets& mmmOffsets() {
  static const MmmOffsets o = [] {
    const JointLayout& m = *mmmLayout();
    auto at = [&](const char* n) { return m.at(n).offset; };
    return MmmOffsets{at("tRT"), at("RT"), at("SB"), at("VC7"), at("P"), at("VT6"), at("LSC"),
                      at("LS"),  at("LE"), at("LW"), at("RSC"), at("RS"), at("RE"), at("RW")};
  }();
  return o;
}

}  // namespace mmmsim::converters::detail
