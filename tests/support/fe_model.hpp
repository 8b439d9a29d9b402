// SPDX-License-Identifier: MIT
/// \file
/// \brief An independent finite-element model of a chain, to check the exact transfer-matrix core.
///
/// Nothing here uses the transfer matrices, the state [-w, psi, M, V] or its signs: only the
/// physical parameters of the chain's elements are read. The model is the textbook one:
///
///  - nodes carry the deflection w and the rotation theta = dw/dz (the usual FE convention,
///    the opposite sign of the transfer-matrix psi);
///  - each beam is cut into equal Hermite-cubic Euler-Bernoulli elements with the consistent
///    mass matrix (mu h / 420 [156 22h 54 -13h; ...]) and stiffness EI / h^3 [12 6h -12 6h; ...];
///  - a point mass adds m to the w DOF and J to the theta DOF of its node;
///  - a beam's Kelvin-Voigt damping time c adds c K_e (to C) in each element;
///  - a ground spring/damper adds k (to K) and c (to C) on the w DOF;
///  - a rotary joint starts a new theta DOF after it, sharing w, and couples the two rotations
///    by (k + kp) and (c + kv) times [1 -1; -1 1] (the feedback u = -(kp theta + kv theta_dot)
///    acts as an added spring and damper);
///  - a rigid link of length l is a kinematic constraint, w_right = w_left + l theta,
///    theta_right = theta_left, imposed exactly by expressing the right station's DOFs as linear
///    forms in the left's (no stiff element, so no ill-conditioning); a rigid body is
///    link(e), mass (m, J about the centre), link(l - e);
///  - clamped (w = theta = 0), pinned (w = 0), sliding (theta = 0) and free ends are linear
///    constraints, eliminated with an orthonormal null-space basis.
///
/// The quadratic eigenproblem (s^2 M + s C + K) q = 0 is solved through the 2n x 2n first-order
/// form A z = s B z, A = [0 I; -K -C], B = [I 0; 0 M], by the real QZ algorithm
/// (Eigen::GeneralizedEigenSolver), which also copes with a singular M (a DOF without inertia
/// gives infinite eigenvalues, discarded).
///
/// Discretisation error: for Hermite cubics with consistent mass the eigenvalue error is
/// O(h^4) (omega^2 is overestimated by ~(beta h)^4 / 720 per element of length h), so halving
/// the mesh should divide the error by ~16.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <stdexcept>
#include <variant>
#include <vector>

#include "flexarm/chain/chain.hpp"

namespace flexarm_test {

template <class Scalar>
struct FeMatrices {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix M, C, K;  ///< reduced: boundary conditions and rigid links eliminated
  int raw_dofs = 0;
};

namespace fe_detail {

template <class Scalar>
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <class Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

/// w and theta at a station, as linear forms in the raw DOF vector (padded as DOFs are added).
template <class Scalar>
struct Station {
  Vector<Scalar> w, theta;
};

enum class Target { mass, damping, stiffness };

/// A local matrix acting on the linear forms `rows`: contributes rows^T local rows to a target.
template <class Scalar>
struct Term {
  Target target;
  std::vector<Vector<Scalar>> rows;
  Matrix<Scalar> local;
};

template <class Scalar>
Vector<Scalar> padded(const Vector<Scalar>& v, int n) {
  Vector<Scalar> out = Vector<Scalar>::Zero(n);
  out.head(v.size()) = v;
  return out;
}

template <class Scalar>
class Assembler {
 public:
  Vector<Scalar> new_dof() {
    ++n_;
    Vector<Scalar> v = Vector<Scalar>::Zero(n_);
    v(n_ - 1) = 1;
    return v;
  }
  void add(Target t, std::vector<Vector<Scalar>> rows, Matrix<Scalar> local) {
    terms_.push_back({t, std::move(rows), std::move(local)});
  }
  void constrain(const Vector<Scalar>& form) { constraints_.push_back(form); }
  int size() const { return n_; }

  FeMatrices<Scalar> finish() const {
    const int n = n_;
    Matrix<Scalar> m = Matrix<Scalar>::Zero(n, n), c = m, k = m;
    for (const auto& term : terms_) {
      Matrix<Scalar> r(static_cast<int>(term.rows.size()), n);
      for (std::size_t i = 0; i < term.rows.size(); ++i) r.row(static_cast<int>(i)) = padded(term.rows[i], n).transpose();
      Matrix<Scalar>& target = term.target == Target::mass ? m : term.target == Target::damping ? c : k;
      target += r.transpose() * term.local * r;
    }
    // null-space basis Z of the constraints G q = 0: the trailing columns of Q in G^T = Q R
    Matrix<Scalar> z;
    if (constraints_.empty()) {
      z = Matrix<Scalar>::Identity(n, n);
    } else {
      Matrix<Scalar> gt(n, static_cast<int>(constraints_.size()));
      for (std::size_t i = 0; i < constraints_.size(); ++i) gt.col(static_cast<int>(i)) = padded(constraints_[i], n);
      Eigen::ColPivHouseholderQR<Matrix<Scalar>> qr(gt);
      const int rank = static_cast<int>(qr.rank());
      const Matrix<Scalar> q = qr.householderQ();
      z = q.rightCols(n - rank);
    }
    FeMatrices<Scalar> out;
    out.M = z.transpose() * m * z;
    out.C = z.transpose() * c * z;
    out.K = z.transpose() * k * z;
    out.raw_dofs = n;
    return out;
  }

 private:
  int n_ = 0;
  std::vector<Term<Scalar>> terms_;
  std::vector<Vector<Scalar>> constraints_;
};

template <class Scalar>
void apply_boundary(Assembler<Scalar>& a, const Station<Scalar>& st, flexarm::Boundary b) {
  switch (b) {
    case flexarm::Boundary::clamped:
      a.constrain(st.w);
      a.constrain(st.theta);
      break;
    case flexarm::Boundary::pinned: a.constrain(st.w); break;
    case flexarm::Boundary::sliding: a.constrain(st.theta); break;
    case flexarm::Boundary::free: break;
  }
}

template <class Scalar>
void rigid_link(Station<Scalar>& st, Scalar l, int n) {
  st.w = padded(st.w, n) + l * padded(st.theta, n);
}

template <class Scalar>
void point_mass(Assembler<Scalar>& a, const Station<Scalar>& st, Scalar m, Scalar j) {
  if (m != 0) a.add(Target::mass, {st.w}, Matrix<Scalar>::Constant(1, 1, m));
  if (j != 0) a.add(Target::mass, {st.theta}, Matrix<Scalar>::Constant(1, 1, j));
}

}  // namespace fe_detail

/// Assembles M, C, K of `chain` with `elements_per_beam` Hermite elements in every beam.
template <class Scalar>
FeMatrices<Scalar> assemble_fe(const flexarm::BasicChain<Scalar>& chain, int elements_per_beam) {
  using namespace fe_detail;
  if (elements_per_beam < 1) throw std::invalid_argument("elements_per_beam must be >= 1");
  Assembler<Scalar> a;
  Station<Scalar> st{a.new_dof(), a.new_dof()};
  auto size = [&]() { return a.size(); };
  apply_boundary(a, st, chain.left());
  for (const auto& e : chain.elements()) {
    if (const auto* b = std::get_if<flexarm::BasicBeam<Scalar>>(&e)) {
      const Scalar h = b->length / Scalar(elements_per_beam);
      Matrix<Scalar> ke(4, 4), me(4, 4);
      ke << 12, 6 * h, -12, 6 * h,  //
          6 * h, 4 * h * h, -6 * h, 2 * h * h,  //
          -12, -6 * h, 12, -6 * h,  //
          6 * h, 2 * h * h, -6 * h, 4 * h * h;
      ke *= b->EI / (h * h * h);
      me << 156, 22 * h, 54, -13 * h,  //
          22 * h, 4 * h * h, 13 * h, -3 * h * h,  //
          54, 13 * h, 156, -22 * h,  //
          -13 * h, -3 * h * h, -22 * h, 4 * h * h;
      me *= b->mu * h / Scalar(420);
      for (int i = 0; i < elements_per_beam; ++i) {
        Station<Scalar> next{a.new_dof(), a.new_dof()};
        a.add(Target::stiffness, {st.w, st.theta, next.w, next.theta}, ke);
        a.add(Target::mass, {st.w, st.theta, next.w, next.theta}, me);
        // Kelvin-Voigt: the moment EI (w'' + c dw''/dt) adds c K_e to the damping matrix
        if (b->damping_time != Scalar(0)) a.add(Target::damping, {st.w, st.theta, next.w, next.theta}, b->damping_time * ke);
        st = next;
      }
    } else if (const auto* j = std::get_if<flexarm::BasicRotaryJoint<Scalar>>(&e)) {
      Vector<Scalar> theta_right = a.new_dof();
      Matrix<Scalar> coupling(2, 2);
      coupling << 1, -1, -1, 1;
      const Scalar k = j->stiffness + j->position_gain, c = j->damping + j->velocity_gain;
      if (k != 0) a.add(Target::stiffness, {st.theta, theta_right}, k * coupling);
      if (c != 0) a.add(Target::damping, {st.theta, theta_right}, c * coupling);
      st.theta = theta_right;
    } else if (const auto* pm = std::get_if<flexarm::BasicPointMass<Scalar>>(&e)) {
      point_mass(a, st, pm->mass, pm->inertia);
    } else if (const auto* sp = std::get_if<flexarm::BasicTranslationalSpring<Scalar>>(&e)) {
      if (sp->stiffness != 0) a.add(Target::stiffness, {st.w}, Matrix<Scalar>::Constant(1, 1, sp->stiffness));
      if (sp->damping != 0) a.add(Target::damping, {st.w}, Matrix<Scalar>::Constant(1, 1, sp->damping));
    } else if (const auto* l = std::get_if<flexarm::BasicRigidLink<Scalar>>(&e)) {
      rigid_link(st, l->length, size());
    } else if (const auto* rb = std::get_if<flexarm::BasicRigidBody<Scalar>>(&e)) {
      rigid_link(st, rb->center_offset, size());
      point_mass(a, st, rb->mass, rb->inertia);
      rigid_link(st, rb->length - rb->center_offset, size());
    } else {
      throw std::logic_error("fe_model: unknown element type");
    }
  }
  apply_boundary(a, st, chain.right());
  return a.finish();
}

namespace fe_detail {

/// The finite eigenvalues s of A z = s B z by the real QZ algorithm, ordered by |s| and then by
/// the imaginary part (the order of flexarm::RootSet).
template <class Scalar>
std::vector<std::complex<Scalar>> finite_eigenvalues(const Matrix<Scalar>& a, const Matrix<Scalar>& b) {
  // Eigen's RealQZ takes a random shift (std::rand) when an eigenvalue has not split after 24
  // iterations, so without a seed of its own its convergence depends on what drew from
  // std::rand before it in the process: a pencil with infinite eigenvalues converged when its
  // test ran alone and not in the full run. Each attempt starts from a fixed seed, and a few
  // seeds are tried (the shifts change the eigenvalues only by rounding, not whether they are right).
  Eigen::GeneralizedEigenSolver<Matrix<Scalar>> solver;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    std::srand(seed);
    solver.compute(a, b, false);
    if (solver.info() == Eigen::Success) break;
  }
  if (solver.info() != Eigen::Success) throw std::runtime_error("fe_model: QZ did not converge (8 seeds of its random shifts tried)");
  std::vector<std::complex<Scalar>> out;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const std::complex<Scalar> alpha = solver.alphas()(i);
    const Scalar beta = solver.betas()(i);
    // infinite eigenvalues (a DOF without inertia) have beta ~ 0: |s| beyond 1e-3 / eps is
    // taken as infinite (no beam mode of a test model comes near)
    if (!(std::abs(beta) > Scalar(1e3) * std::numeric_limits<Scalar>::epsilon() * std::abs(alpha))) continue;
    out.push_back(alpha / beta);
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    return std::abs(x) != std::abs(y) ? std::abs(x) < std::abs(y) : x.imag() < y.imag();
  });
  return out;
}

}  // namespace fe_detail

/// Eigenvalues s of (s^2 M + s C + K) q = 0, finite ones only, ordered by |s| and then by the
/// imaginary part (the order of flexarm::RootSet).
template <class Scalar>
std::vector<std::complex<Scalar>> fe_eigenvalues(const FeMatrices<Scalar>& fe) {
  using Matrix = fe_detail::Matrix<Scalar>;
  const auto n = fe.M.rows();
  Matrix a = Matrix::Zero(2 * n, 2 * n), b = Matrix::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -fe.K;
  a.bottomRightCorner(n, n) = -fe.C;
  b.topLeftCorner(n, n).setIdentity();
  b.bottomRightCorner(n, n) = fe.M;
  return fe_detail::finite_eigenvalues<Scalar>(a, b);
}


/// The generalized force vector r of joint `joint` in the reduced coordinates: its angle is
/// r^T q (up to a sign that a collocated loop does not see) and a torque across it is r u. Read
/// off the assembly itself: a unit position gain adds exactly r r^T to K (see the file comment).
template <class Scalar>
fe_detail::Vector<Scalar> fe_joint_vector(const flexarm::BasicChain<Scalar>& chain, std::size_t joint, int elements_per_beam) {
  const auto& j = std::get<flexarm::BasicRotaryJoint<Scalar>>(chain.element(joint));
  const auto base = assemble_fe(chain, elements_per_beam);
  const auto unit = assemble_fe(chain.with_joint_gains(joint, j.position_gain + Scalar(1), j.velocity_gain), elements_per_beam);
  const fe_detail::Matrix<Scalar> rr = unit.K - base.K;
  Eigen::Index k = 0;
  rr.diagonal().maxCoeff(&k);
  return rr.col(k) / std::sqrt(rr(k, k));
}

/// Eigenvalues of the FE model with a compensator x_c' = A x_c + B y, u = -C x_c closed around
/// joint `joint` (its angle measured, its torque applied: m = p = 1), from the first-order form
/// of [q, q', x_c] by QZ; ordered as fe_eigenvalues.
template <class Scalar>
std::vector<std::complex<Scalar>> fe_compensated_eigenvalues(const flexarm::BasicChain<Scalar>& chain, std::size_t joint,
                                                             int elements_per_beam, const fe_detail::Matrix<Scalar>& ac,
                                                             const fe_detail::Matrix<Scalar>& bc, const fe_detail::Matrix<Scalar>& cc) {
  using Matrix = fe_detail::Matrix<Scalar>;
  const auto fe = assemble_fe(chain, elements_per_beam);
  const auto r = fe_joint_vector(chain, joint, elements_per_beam);
  const auto n = fe.M.rows(), q = ac.rows();
  Matrix a = Matrix::Zero(2 * n + q, 2 * n + q), b = Matrix::Identity(2 * n + q, 2 * n + q);
  a.block(0, n, n, n).setIdentity();
  a.block(n, 0, n, n) = -fe.K;
  a.block(n, n, n, n) = -fe.C;
  a.block(n, 2 * n, n, q) = -r * cc.row(0);         // M q'' = ... + r u, u = -C x_c
  a.block(2 * n, 0, q, n) = bc.col(0) * r.transpose();  // x_c' = A x_c + B (r^T q)
  a.block(2 * n, 2 * n, q, q) = ac;
  b.block(n, n, n, n) = fe.M;
  return fe_detail::finite_eigenvalues<Scalar>(a, b);
}

// Compiled once, in tests/support/fe_model.cpp, for the scalars the tests use: the real QZ
// (Eigen::GeneralizedEigenSolver) and the assembly's column-pivoting QR would otherwise be
// instantiated again in every test file that includes this header (several are compiled on
// their own, outside the unity group of tests/CMakeLists.txt), twice per test command (the
// release and the sanitizer trees). The assembly for double and long double (the time-response
// test integrates the FE model in long double), the eigenvalues for double; anything else is
// instantiated where it is used.
#define FLEXARM_TEST_FE_ASSEMBLY(prefix, S) prefix FeMatrices<S> assemble_fe<S>(const flexarm::BasicChain<S>&, int);
#define FLEXARM_TEST_FE_EIGENVALUES(prefix, S)                                                                    \
  prefix std::vector<std::complex<S>> fe_detail::finite_eigenvalues<S>(const fe_detail::Matrix<S>&,                \
                                                                       const fe_detail::Matrix<S>&);               \
  prefix std::vector<std::complex<S>> fe_eigenvalues<S>(const FeMatrices<S>&);                                    \
  prefix fe_detail::Vector<S> fe_joint_vector<S>(const flexarm::BasicChain<S>&, std::size_t, int);                \
  prefix std::vector<std::complex<S>> fe_compensated_eigenvalues<S>(const flexarm::BasicChain<S>&, std::size_t, int, \
                                                                    const fe_detail::Matrix<S>&,                  \
                                                                    const fe_detail::Matrix<S>&,                  \
                                                                    const fe_detail::Matrix<S>&);
FLEXARM_TEST_FE_ASSEMBLY(extern template, double)
FLEXARM_TEST_FE_ASSEMBLY(extern template, long double)
FLEXARM_TEST_FE_EIGENVALUES(extern template, double)

}  // namespace flexarm_test
