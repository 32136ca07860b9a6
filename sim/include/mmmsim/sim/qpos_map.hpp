#pragma once
// The explicit permutation between a JointLayout's vector (files, converters: mm and rad, e.g.
// the seed's MMM order where SB and VC7 come before P and VT6) and MuJoCo qpos addresses
// (metres and radians). Translation components are divided by 1000 on the way in.
#include <Eigen/Core>
#include <vector>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::sim {

class QposMap {
 public:
  /// Every component of the layout must name a 1-DoF (hinge or slide) joint of the model;
  /// throws InputError listing every missing component. Model joints that the layout does not
  /// name are left alone by toQpos (e.g. finger joints).
  QposMap(const LayoutPtr& layout, const Model& model);

  const LayoutPtr& layout() const { return layout_; }
  /// qpos address of layout entry i.
  int qposAddress(int i) const { return qpos_address_[static_cast<size_t>(i)]; }
  const std::vector<int>& qposAddresses() const { return qpos_address_; }
  /// Scale from the file unit to MuJoCo's for entry i (0.001 for Translation, 1 for Rotation).
  double scale(int i) const { return scale_[static_cast<size_t>(i)]; }
  int size() const { return static_cast<int>(qpos_address_.size()); }

  /// Writes the layout vector (mm, rad) into qpos (m, rad); untouched entries keep their value.
  /// layout_vector must have layout()->dof() entries; qpos must have nq entries.
  void toQpos(const double* layout_vector, double* qpos) const;
  void toQpos(const Eigen::Ref<const Eigen::VectorXd>& layout_vector, Eigen::Ref<Eigen::VectorXd> qpos) const;
  /// Reads the layout vector (mm, rad) from qpos (m, rad).
  void fromQpos(const double* qpos, double* layout_vector) const;
  void fromQpos(const Eigen::Ref<const Eigen::VectorXd>& qpos, Eigen::Ref<Eigen::VectorXd> layout_vector) const;

 private:
  LayoutPtr layout_;
  int nq_ = 0;
  std::vector<int> qpos_address_;
  std::vector<double> scale_;
};

}  // namespace mmmsim::sim
