#include "rigid_init.hpp"

#include <Eigen/SVD>
#include <stdexcept>

namespace mmmsim::markerfit::detail {

RigidTransform kabsch(const Eigen::Matrix3Xd& p_model, const Eigen::Matrix3Xd& p_measured) {
  if (p_model.cols() < 3 || p_model.cols() != p_measured.cols())
    throw std::invalid_argument("kabsch: need at least 3 corresponding points");
  const Eigen::Vector3d c_model = p_model.rowwise().mean();
  const Eigen::Vector3d c_meas = p_measured.rowwise().mean();
  const Eigen::Matrix3d H = (p_model.colwise() - c_model) * (p_measured.colwise() - c_meas).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1.0;
  RigidTransform T;
  T.R = svd.matrixV() * D * svd.matrixU().transpose();
  T.t = c_meas - T.R * c_model;
  return T;
}

}  // namespace mmmsim::markerfit::detail
