#include "tracking/track_fusion.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace standoff::tracking {
namespace {

void symmetrise(TargetMatrix& P) { P = 0.5 * (P + P.transpose()).eval(); }

// Both tracks in one basis that makes Pa the identity and Pb diagonal: with Pa = L L^T and
// L^-1 Pb L^-T = U diag(lambda) U^T, G = L U gives Pa = G G^T and Pb = G diag(lambda) G^T.
// The CI covariance for weight w is then P(w) = G diag(g(w)) G^T with
// g_i(w) = lambda_i / (w lambda_i + 1 - w), so each criterion evaluation is six scalar terms
// instead of a 6x6 factorisation.
struct JointBasis {
  TargetMatrix L;  // Cholesky factor of Pa
  TargetMatrix U;  // eigenvectors of L^-1 Pb L^-T
  TargetMatrix G;  // L U
  TargetVector lambda;
  TargetVector column_norms2;  // |G e_i|^2, for tr P(w) = sum_i |G e_i|^2 g_i(w)
};

bool jointBasis(const TargetMatrix& Pa, const TargetMatrix& Pb, JointBasis& basis) {
  const Eigen::LLT<TargetMatrix> llt(Pa);
  if (llt.info() != Eigen::Success) return false;
  const auto L = llt.matrixL();
  const TargetMatrix Linv_Pb = L.solve(Pb);
  TargetMatrix C = L.solve(Linv_Pb.transpose());
  symmetrise(C);
  const Eigen::SelfAdjointEigenSolver<TargetMatrix> eigen(C);
  if (eigen.info() != Eigen::Success) return false;
  basis.lambda = eigen.eigenvalues();
  // Pb positive definite <=> all lambda > 0; a tiny relative floor keeps g finite.
  if (!(basis.lambda.minCoeff() > 1e-14 * basis.lambda.maxCoeff())) return false;
  basis.L = llt.matrixL();
  basis.U = eigen.eigenvectors();
  basis.G = basis.L * basis.U;
  basis.column_norms2 = basis.G.colwise().squaredNorm().transpose();
  return basis.G.allFinite();
}

TargetVector weightsOf(const JointBasis& basis, double w) {
  return basis.lambda.array() / (w * basis.lambda.array() + (1.0 - w));
}

// tr P(w), or det P(w) / det Pa = prod g_i (six factors of moderate size: no overflow risk,
// and no logarithms in the loop). Trace and log det are convex in w, so both are unimodal.
double criterionAt(const JointBasis& basis, double w, IntersectionCriterion criterion) {
  const TargetVector g = weightsOf(basis, w);
  if (criterion == IntersectionCriterion::MinimiseDeterminant) return g.prod();
  return basis.column_norms2.dot(g);
}

// Golden-section search for the convex criterion on [0, 1]; the end points are checked
// explicitly because the minimum often sits on one (one track much better than the other).
double optimalWeight(const JointBasis& basis, const FusionOptions& options) {
  constexpr double kInvPhi = 0.6180339887498949;
  const IntersectionCriterion c = options.criterion;
  double lo = 0.0;
  double hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo);
  double x2 = lo + kInvPhi * (hi - lo);
  double f1 = criterionAt(basis, x1, c);
  double f2 = criterionAt(basis, x2, c);
  while (hi - lo > options.weight_tolerance) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = criterionAt(basis, x1, c);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = criterionAt(basis, x2, c);
    }
  }
  double best_w = 0.5 * (lo + hi);
  double best_f = criterionAt(basis, best_w, c);
  for (double end : {0.0, 1.0}) {
    const double f = criterionAt(basis, end, c);
    if (f < best_f) {
      best_f = f;
      best_w = end;
    }
  }
  return best_w;
}

}  // namespace

std::string FusionOptions::validate() const {
  if (!(weight_tolerance > 0.0 && weight_tolerance < 1.0))
    return "weight_tolerance must be in (0, 1)";
  return {};
}

Track fuseTwoTracks(const Track& own, const Track& partner) {
  const TargetMatrix S = own.P + partner.P;
  const Eigen::LLT<TargetMatrix> llt(S);
  if (llt.info() != Eigen::Success || !partner.x.allFinite()) return own;
  // P1 (P1+P2)^-1 = ((P1+P2)^-1 P1)^T since both are symmetric.
  const TargetMatrix gain = llt.solve(own.P).transpose();
  Track fused;
  fused.x = own.x + gain * (partner.x - own.x);
  fused.P = own.P - gain * own.P;
  symmetrise(fused.P);
  return fused;
}

Track covarianceIntersection(const Track& a, const Track& b, const FusionOptions& options,
                             double* weight_out) {
  if (weight_out) *weight_out = 1.0;
  JointBasis basis;
  if (!b.x.allFinite() || !jointBasis(a.P, b.P, basis)) return a;
  const double w = optimalWeight(basis, options);
  const TargetVector g = weightsOf(basis, w);
  // In the joint basis (coordinates G^-1 x) the information-weighted mean is diagonal:
  //   x = G diag(g) [w G^-1 xa + (1-w) diag(lambda)^-1 G^-1 xb].
  // G^-1 = U^T L^-1 (U orthogonal), so no general inverse is needed.
  const auto L = basis.L.triangularView<Eigen::Lower>();
  const TargetVector ya = basis.U.transpose() * L.solve(a.x);
  const TargetVector yb = basis.U.transpose() * L.solve(b.x);
  const TargetVector y = w * ya + (1.0 - w) * yb.cwiseQuotient(basis.lambda);
  Track fused;
  fused.x = basis.G * g.cwiseProduct(y);
  fused.P = basis.G * g.asDiagonal() * basis.G.transpose();
  symmetrise(fused.P);
  if (!fused.x.allFinite() || !fused.P.allFinite()) return a;
  if (weight_out) *weight_out = w;
  return fused;
}

Track fuseTracks(const Track& own, const std::vector<Track>& partners,
                 const FusionOptions& options) {
  Track fused = own;
  for (const Track& partner : partners) fused = covarianceIntersection(fused, partner, options);
  return fused;
}

}  // namespace standoff::tracking
