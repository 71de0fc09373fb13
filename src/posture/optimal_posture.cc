#include "terrapod/posture/optimal_posture.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "terrapod/posture/posture_distance.h"

namespace terrapod {

OptimalPosture SolveOptimalPosture(const Posture& current, const Posture& reference) {
  const int n = current.leg_count;
  Vec3 p_mean = Vec3::Zero(), r_mean = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    p_mean += current.p_BF[i];
    r_mean += reference.p_BF[i];
  }
  p_mean /= n;
  r_mean /= n;
  // cross-covariance of the centred polygons; its SVD gives the best rotation
  Mat3 H = Mat3::Zero();
  for (int i = 0; i < n; ++i) {
    H += (current.p_BF[i] - p_mean) * (reference.p_BF[i] - r_mean).transpose();
  }
  Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;

  OptimalPosture best;
  best.R = svd.matrixV() * D * svd.matrixU().transpose();
  best.t = r_mean - best.R * p_mean;
  best.omega = OmegaOf(best.R, best.t);
  best.posture.leg_count = n;
  for (int i = 0; i < n; ++i) best.posture.p_BF[i] = best.R * current.p_BF[i] + best.t;
  best.distance = Distance(best.posture, reference);
  return best;
}

}  // namespace terrapod
