// SPDX-License-Identifier: MIT
/// \file
/// \brief Natural frequencies of a conservative chain counted without a contour (Wittrick-Williams).
///
/// For a chain without dampers or velocity feedback every element is real-symmetric in omega,
/// the eigenvalues are s = +-i omega, and the number of natural frequencies below omega is
/// available exactly from one evaluation (Wittrick & Williams 1971, "A general algorithm for
/// computing natural frequencies of elastic structures", Q. J. Mech. Appl. Math. 24):
///
///   J(omega) = sum over beams of J0_beam(omega) + s{K(omega)},
///
/// J0_beam the beam's own clamped-clamped natural frequencies below omega (closed form) and
/// s{K} the number of negative pivots of the assembled dynamic stiffness matrix, eliminated
/// without interchanges. The chain is swept from left to right, eliminating each degree of
/// freedom as soon as no later element touches it (a block Sturm sequence): the cost is one
/// pass over the elements, no matrix is stored. docs/wittrick_williams.md says what is counted,
/// how rigid-body modes are handled and what it costs.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/chain/characteristic.hpp"
#include "flexarm/detail/beam_functions.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/root_set.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

namespace detail {
/// A number for a message, 6 significant digits (std::to_string prints 1e-7 as 0.000000).
template <class Scalar>
std::string format_number(Scalar x) {
  std::ostringstream out;
  out.precision(6);
  out << static_cast<double>(x);
  return out.str();
}
}  // namespace detail

/// Whether a chain qualifies for the count, and if not, which element and field prevent it.
struct ConservativeCheck {
  bool conservative = false;
  /// empty when conservative; else e.g. "/chain/1/damping = 0.1: a damper dissipates energy ..."
  std::string reason;
  explicit operator bool() const { return conservative; }
};

/// \brief Whether every element of the chain is real-symmetric in omega (no dissipation, no
/// velocity feedback, no negative stiffness), so that all eigenvalues lie on the imaginary axis
/// and the Wittrick-Williams count applies.
///
/// Qualify: undamped beams (damping_time 0), point masses (any m, J), rigid links and rigid bodies, ground springs without
/// damper, rotary joints with damping + velocity_gain == 0 and stiffness + position_gain >= 0
/// (0 is a free hinge). Refused: any damper or velocity gain (eigenvalues leave the axis), and a
/// joint with stiffness + position_gain < 0 (a negative spring can make an eigenvalue real,
/// s^2 > 0, which a count of frequencies cannot see).
template <class Scalar>
ConservativeCheck is_conservative(const BasicChain<Scalar>& chain, const std::string& field = "/chain") {
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const std::string where = field + "/" + std::to_string(i);
    const auto& e = chain.element(i);
    if (const auto* j = std::get_if<BasicRotaryJoint<Scalar>>(&e)) {
      if (j->damping + j->velocity_gain != Scalar(0))
        return {false, where + "/damping + velocity_gain = " + detail::format_number(j->damping + j->velocity_gain) +
                           ": a joint damper or velocity feedback moves the eigenvalues off the imaginary axis "
                           "(use find_eigenvalues)"};
      if (j->stiffness + j->position_gain < Scalar(0))
        return {false, where + "/stiffness + position_gain = " +
                           detail::format_number(j->stiffness + j->position_gain) +
                           ": a negative joint stiffness can give real eigenvalues (s^2 > 0), which a count of "
                           "natural frequencies does not see (use find_eigenvalues)"};
    } else if (const auto* b = std::get_if<BasicBeam<Scalar>>(&e)) {
      if (b->damping_time != Scalar(0))
        return {false, where + "/damping_time = " + detail::format_number(b->damping_time) +
                           ": a beam's material damping moves the eigenvalues off the imaginary axis (use find_eigenvalues)"};
    } else if (const auto* k = std::get_if<BasicTranslationalSpring<Scalar>>(&e)) {
      if (k->damping != Scalar(0))
        return {false, where + "/damping = " + detail::format_number(k->damping) +
                           ": a damper moves the eigenvalues off the imaginary axis (use find_eigenvalues)"};
    }
  }
  return {true, ""};
}

/// The count of natural frequencies below omega.
struct NaturalFrequencyCount {
  /// Natural frequencies omega_k < omega (strictly), with multiplicity; the rigid-body motions
  /// are frequencies 0, so they are included for every omega > 0 (and nothing is below 0).
  /// Meaningful only when status is converged.
  int count = 0;
  int zero_modes = 0;  ///< rigid-body motions of the chain (frequency 0), from its kinematics
  int member_count = 0;  ///< sum over beams of J0 (their clamped-clamped frequencies below omega)
  int sign_count = 0;    ///< s{K(omega)}: negative pivots of the dynamic stiffness
  /// converged; failed: the chain does not qualify (is_conservative), omega is below the
  /// resolution of the rigid-body modes, or the stiffness is singular at every omega tried (a
  /// massless mechanism: a part that can move without deforming and without inertia)
  Status status = Status::failed;
  std::string message;
};

namespace detail {

/// J0 of a beam: its clamped-clamped natural frequencies below omega, the roots of
/// cos b cosh b = 1 with b_n < b: J0 = i - (1 - (-1)^i sg(1 - cos b cosh b)) / 2, i = floor(b / pi)
/// (Wittrick & Williams 1971; continuous across b = i pi, so the rounding of floor is harmless).
/// d is sech b - cos b, of the sign of 1 - cos b cosh b (no overflow).
template <class Scalar>
int clamped_clamped_count(Scalar b, Scalar d) {
  using std::floor;
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  const Scalar q = floor(b / pi);
  // i beyond the range of int: 2^31 pi in b is 1e19 modes, far beyond any search
  const int i = static_cast<int>(q);
  const int sg = d > 0 ? 1 : (d < 0 ? -1 : 0);
  const int parity = (i % 2 == 0) ? 1 : -1;
  return i - (1 - parity * sg) / 2;
}

/// The 4x4 dynamic stiffness of a Bernoulli-Euler beam at frequency omega >= 0, on the degrees
/// of freedom (w_0, theta_0, w_L, theta_L), theta = dw/dz (z along the beam), with the forces
/// (V, M) at the two ends that hold those displacements in harmonic motion (the usual finite
/// element signs; Banerjee 1997 or Williams & Wittrick 1970):
///
///   f1 = b^3 (c S + s C) / d,  f2 = b^2 s S / d,  f3 = b (s C - c S) / d,
///   f4 = b (S - s) / d,        f5 = b^3 (S + s) / d, f6 = b^2 (C - c) / d,
///   K = [f1 EI/L^3, f2 EI/L^2, -f5 EI/L^3, f6 EI/L^2; .., f3 EI/L, -f6 EI/L^2, f4 EI/L; ...]
///
/// with b = L (mu omega^2 / EI)^(1/4), c, s = cos b, sin b, C, S = cosh b, sinh b,
/// d = 1 - c C. Overflow of cosh at large b is avoided by dividing every f and d by cosh b:
/// S/C = tanh b and 1/C = sech b, both from exp(-b), bounded for any b (a beam 3000 rad long in
/// b stays finite). Small b (< series_limit) uses C0..C3 (sec. 3.2) and the exact identities
/// d = 2 b^4 (C2^2 - C1 C3), c S + s C = 2 b (C0 C1 - b^4 C2 C3), s C - c S = 2 b^3 (C1 C2 - C0 C3),
/// s S = b^2 (C1^2 - b^4 C3^2), S + s = 2 b C1, C - c = 2 b^2 C2, S - s = 2 b^3 C3, so that the
/// b^4 cancels analytically (at b = 0 this is the static stiffness 12, 6L, 4L^2, 2L^2).
/// \return false when d is exactly 0 (omega is a clamped-clamped frequency of the beam to the
///   last bit; the stiffness is infinite there)
template <class Scalar>
bool beam_dynamic_stiffness(const BasicBeam<Scalar>& beam, Scalar omega, Eigen::Matrix<Scalar, 4, 4>& k, int& j0) {
  using std::cos;
  using std::exp;
  using std::expm1;
  using std::sin;
  using std::sqrt;
  const Scalar L = beam.length, EI = beam.EI;
  const Scalar b = L * beam.wavenumber_scale() * sqrt(omega);
  j0 = 0;
  Scalar f1, f2, f3, f4, f5, f6;
  if (b < Tolerances<Scalar>::count_series_limit()) {
    const Scalar b4 = b * b * b * b;
    const auto cs = beam_functions_series(Complex<Scalar>(b4));
    const Scalar c0 = cs[0].real(), c1 = cs[1].real(), c2 = cs[2].real(), c3 = cs[3].real();
    const Scalar d = c2 * c2 - c1 * c3;  // d / (2 b^4): about 1/12, never 0 for b < 4.73
    f1 = (c0 * c1 - b4 * c2 * c3) / d;
    f2 = (c1 * c1 - b4 * c3 * c3) / (Scalar(2) * d);
    f3 = (c1 * c2 - c0 * c3) / d;
    f4 = c3 / d;
    f5 = c1 / d;
    f6 = c2 / d;
  } else {
    Scalar c, s;
    cos_sin(b, c, s);
    const Scalar e = exp(-b), e2 = e * e;
    const Scalar sech = Scalar(2) * e / (Scalar(1) + e2), tanh_b = -expm1(Scalar(-2) * b) / (Scalar(1) + e2);
    const Scalar d = sech - c;  // (1 - c C) / C
    if (d == Scalar(0)) return false;
    j0 = clamped_clamped_count(b, d);  // from the same d as the stiffness, so the two agree near its poles
    const Scalar b2 = b * b, b3 = b2 * b;
    f1 = b3 * (c * tanh_b + s) / d;
    f2 = b2 * s * tanh_b / d;
    f3 = b * (s - c * tanh_b) / d;
    f4 = b * (tanh_b - s * sech) / d;
    f5 = b3 * (tanh_b + s * sech) / d;
    f6 = b2 * (Scalar(1) - c * sech) / d;
  }
  const Scalar k3 = EI / (L * L * L), k2 = EI / (L * L), k1 = EI / L;
  k << f1 * k3, f2 * k2, -f5 * k3, f6 * k2,  //
      f2 * k2, f3 * k1, -f6 * k2, f4 * k1,   //
      -f5 * k3, -f6 * k2, f1 * k3, -f2 * k2,  //
      f6 * k2, f4 * k1, -f2 * k2, f3 * k1;
  return true;
}

/// The block Sturm sweep: the dynamic stiffness assembled and eliminated element by element.
///
/// The displacement (w, theta) of the current station is G u, u the degrees of freedom not yet
/// eliminated (at most 4 of them); A is their accumulated stiffness. An element adds its terms
/// through G (and its own new degrees of freedom); any degree of freedom that G no longer refers
/// to receives no further terms and is eliminated at once (its pivot's sign counted, the Schur
/// complement kept). Eliminating in this order is Gaussian elimination without interchanges of
/// K in one fixed ordering of its unknowns, so the negative pivots count the negative
/// eigenvalues of K (Sylvester's law of inertia); a change of variables u = R z (a congruence)
/// and the restriction to the right end's constraints keep that count for the constrained K.
template <class Scalar>
class SturmSweep {
 public:
  static constexpr int kMax = 6;
  using Matrix = Eigen::Matrix<Scalar, kMax, kMax>;
  using Row = Eigen::Matrix<Scalar, 1, kMax>;

  SturmSweep(Boundary left, Scalar omega) : omega_(omega), omega2_(omega * omega) {
    a_.setZero();
    g_.setZero();
    switch (left) {
      case Boundary::clamped: n_ = 0; break;
      case Boundary::pinned: n_ = 1; g_(1, 0) = 1; break;   // w = 0, theta free
      case Boundary::sliding: n_ = 1; g_(0, 0) = 1; break;  // theta = 0, w free
      case Boundary::free: n_ = 2; g_(0, 0) = 1; g_(1, 1) = 1; break;
    }
  }

  /// false: a pivot was exactly zero or not finite, or a beam's stiffness was infinite
  bool ok() const { return ok_; }
  int negatives() const { return negatives_; }
  int members() const { return members_; }

  void add(const BasicElement<Scalar>& e) {
    if (const auto* beam = std::get_if<BasicBeam<Scalar>>(&e)) {
      add_beam(*beam);
    } else if (const auto* joint = std::get_if<BasicRotaryJoint<Scalar>>(&e)) {
      add_joint(joint->stiffness + joint->position_gain);
    } else if (const auto* mass = std::get_if<BasicPointMass<Scalar>>(&e)) {
      add_station(-omega2_ * mass->mass, -omega2_ * mass->inertia);
    } else if (const auto* spring = std::get_if<BasicTranslationalSpring<Scalar>>(&e)) {
      add_station(spring->stiffness, Scalar(0));
    } else if (const auto* link = std::get_if<BasicRigidLink<Scalar>>(&e)) {
      shift(link->length);
    } else if (const auto* body = std::get_if<BasicRigidBody<Scalar>>(&e)) {
      shift(body->center_offset);
      add_station(-omega2_ * body->mass, -omega2_ * body->inertia);
      shift(body->length - body->center_offset);
    }
  }

  /// The right end's constraints, then every remaining degree of freedom eliminated.
  void finish(Boundary right) {
    const auto constrained = constrained_states(right);
    for (int state : constrained) {
      // kMinusW constrains w (row 0 of G), kPsi constrains theta (row 1); M, V are forces
      if (state == kMinusW) constrain(0);
      if (state == kPsi) constrain(1);
    }
    while (ok_ && n_ > 0) eliminate(0);
  }

 private:
  void add_beam(const BasicBeam<Scalar>& beam) {
    Eigen::Matrix<Scalar, 4, 4> k;
    int j0 = 0;
    if (!beam_dynamic_stiffness(beam, omega_, k, j0)) {
      ok_ = false;
      return;
    }
    members_ += j0;
    const int first = grow(2);
    // [G u; v]: the left end's terms through G, the right end's on the new v
    const Eigen::Matrix<Scalar, 2, kMax> g = g_;
    for (int p = 0; p < n_; ++p)
      for (int q = 0; q < n_; ++q) {
        Scalar sum = 0;
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) sum += g(i, p) * k(i, j) * g(j, q);
        a_(p, q) += sum;
      }
    for (int p = 0; p < n_; ++p)
      for (int j = 0; j < 2; ++j) {
        Scalar sum = 0;
        for (int i = 0; i < 2; ++i) sum += g(i, p) * k(i, 2 + j);
        a_(p, first + j) += sum;
        a_(first + j, p) += sum;
      }
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) a_(first + i, first + j) += k(2 + i, 2 + j);
    g_.setZero();
    g_(0, first) = 1;
    g_(1, first + 1) = 1;
    eliminate_unreferenced();
  }

  /// A joint of stiffness k >= 0: theta_right is a new unknown r, the energy k (r - theta_left)^2 / 2.
  /// w is first made a single unknown (a congruence), so that the left slope's unknowns, which
  /// nothing after the joint touches, can be eliminated.
  void add_joint(Scalar k) {
    make_single(0);
    const Row g1 = g_.row(1);
    const int r = grow(1);
    for (int p = 0; p < n_; ++p)
      for (int q = 0; q < n_; ++q) a_(p, q) += k * g1(p) * g1(q);
    for (int p = 0; p < n_; ++p) {
      a_(p, r) -= k * g1(p);
      a_(r, p) -= k * g1(p);
    }
    a_(r, r) += k;
    g_.row(1).setZero();
    g_(1, r) = 1;
    eliminate_unreferenced();
  }

  /// A diagonal station term: kw w^2 / 2 + kt theta^2 / 2 (mass -omega^2 m, spring k).
  void add_station(Scalar kw, Scalar kt) {
    for (int p = 0; p < n_; ++p)
      for (int q = 0; q < n_; ++q) a_(p, q) += kw * g_(0, p) * g_(0, q) + kt * g_(1, p) * g_(1, q);
  }

  /// A rigid offset l: w <- w + l theta (the library's -w grows by l psi, psi = -theta).
  void shift(Scalar l) { g_.row(0) += l * g_.row(1); }

  int grow(int m) {
    if (n_ + m > kMax) throw std::logic_error("flexarm::SturmSweep: too many open unknowns");  // unreachable
    for (int p = n_; p < n_ + m; ++p) {
      a_.row(p).setZero();
      a_.col(p).setZero();
      g_.col(p).setZero();
    }
    const int first = n_;
    n_ += m;
    return first;
  }

  /// Row `row` of G made a single unknown: u = R z with z_j = g u, j the largest |g_j| (so R has
  /// entries of at most 1 in size), A <- R^T A R, G <- G R.
  void make_single(int row) {
    using std::abs;
    int j = -1;
    int nonzero = 0;
    for (int p = 0; p < n_; ++p)
      if (g_(row, p) != Scalar(0)) {
        ++nonzero;
        if (j < 0 || abs(g_(row, p)) > abs(g_(row, j))) j = p;
      }
    if (nonzero <= 1) return;
    // u_j = (z_j - sum_{p != j} g_p z_p) / g_j, u_p = z_p otherwise
    Matrix r = Matrix::Identity();
    const Scalar gj = g_(row, j);
    for (int p = 0; p < n_; ++p) r(j, p) = p == j ? Scalar(1) / gj : -g_(row, p) / gj;
    transform(r);
  }

  /// A <- R^T A R and G <- G R over the open unknowns (explicit loops: at most 6 x 6).
  void transform(const Matrix& r) {
    Matrix ar = Matrix::Zero();
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j)
        for (int k = 0; k < n_; ++k) ar(i, j) += a_(i, k) * r(k, j);
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) {
        Scalar sum = 0;
        for (int k = 0; k < n_; ++k) sum += r(k, i) * ar(k, j);
        a_(i, j) = sum;
      }
    Eigen::Matrix<Scalar, 2, kMax> gr = Eigen::Matrix<Scalar, 2, kMax>::Zero();
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < n_; ++j)
        for (int k = 0; k < n_; ++k) gr(i, j) += g_(i, k) * r(k, j);
    g_ = gr;
  }

  /// The constraint (row of G) u = 0 imposed by substitution: u_j = -sum_{p != j} g_p u_p / g_j,
  /// j the largest |g_j|; the quadratic form on the remaining unknowns. A constraint that G does
  /// not reach (its row is zero: already imposed upstream) changes nothing.
  void constrain(int row) {
    make_single(row);
    for (int p = 0; p < n_; ++p)
      if (g_(row, p) != Scalar(0)) {
        remove(p);
        return;
      }
  }

  void eliminate_unreferenced() {
    for (int p = 0; p < n_ && ok_;) {
      if (g_(0, p) == Scalar(0) && g_(1, p) == Scalar(0))
        eliminate(p);
      else
        ++p;
    }
  }

  /// Gaussian elimination of unknown p: its pivot's sign counted, the Schur complement kept.
  void eliminate(int p) {
    using std::isfinite;
    const Scalar pivot = a_(p, p);
    if (pivot == Scalar(0) || !isfinite(pivot)) {
      ok_ = false;
      return;
    }
    if (pivot < Scalar(0)) ++negatives_;
    for (int i = 0; i < n_; ++i) {
      if (i == p) continue;
      const Scalar f = a_(i, p) / pivot;
      if (f == Scalar(0)) continue;
      for (int j = 0; j < n_; ++j)
        if (j != p) a_(i, j) -= f * a_(p, j);
    }
    remove(p);
  }

  /// Drops unknown p (after elimination or substitution) by moving the later ones up.
  void remove(int p) {
    for (int i = p; i + 1 < n_; ++i) {
      a_.row(i) = a_.row(i + 1);
      g_.col(i) = g_.col(i + 1);
    }
    for (int j = p; j + 1 < n_; ++j) a_.col(j) = a_.col(j + 1);
    --n_;
  }

  Scalar omega_, omega2_;
  Matrix a_;
  Eigen::Matrix<Scalar, 2, kMax> g_;
  int n_ = 0;
  int negatives_ = 0;
  int members_ = 0;
  bool ok_ = true;
};

/// The rigid-body motions of the chain: deflections w(z) linear on every stretch between free
/// joints (stiffness + position_gain = 0: the slope may jump there; a beam, link or body that
/// moves without deforming is straight), continuous, zero at supports (a ground spring with
/// k > 0, pinned or clamped ends) with zero slope at clamped and sliding ends. Their number is
/// the unknowns (w at the left end and one slope per stretch) minus the rank of those
/// constraints (positions scaled by the chain's length; Tolerances::count_rigid_rank).
template <class Scalar>
int rigid_body_modes(const BasicChain<Scalar>& chain) {
  using std::abs;
  const Scalar length = std::max(chain.length(), std::numeric_limits<Scalar>::min());
  int stretches = 1;
  for (const auto& e : chain.elements())
    if (const auto* j = std::get_if<BasicRotaryJoint<Scalar>>(&e))
      if (j->stiffness + j->position_gain == Scalar(0)) ++stretches;
  const int unknowns = 1 + stretches;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  std::vector<Vector> rows;
  Vector w = Vector::Zero(unknowns), theta = Vector::Zero(unknowns);
  w(0) = 1;
  int stretch = 1;
  theta(stretch) = 1;
  auto end_constraints = [&](Boundary b) {
    if (b == Boundary::clamped || b == Boundary::pinned) rows.push_back(w);
    if (b == Boundary::clamped || b == Boundary::sliding) rows.push_back(theta);
  };
  end_constraints(chain.left());
  for (const auto& e : chain.elements()) {
    if (const auto* j = std::get_if<BasicRotaryJoint<Scalar>>(&e)) {
      if (j->stiffness + j->position_gain == Scalar(0)) {
        theta.setZero();
        theta(++stretch) = 1;
      }
    } else if (const auto* k = std::get_if<BasicTranslationalSpring<Scalar>>(&e)) {
      if (k->stiffness > Scalar(0)) rows.push_back(w);
    } else {
      w += (element_length(e) / length) * theta;
    }
  }
  end_constraints(chain.right());
  if (rows.empty()) return unknowns;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> c(static_cast<Eigen::Index>(rows.size()), unknowns);
  for (std::size_t i = 0; i < rows.size(); ++i) c.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  Eigen::FullPivLU<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> lu(c);
  lu.setThreshold(Tolerances<Scalar>::count_rigid_rank());
  return unknowns - static_cast<int>(lu.rank());
}

/// The count at one omega > 0 (the sweep, retried at omega (1 + k nudge) on an exact zero pivot).
template <class Scalar>
bool wittrick_williams_count(const BasicChain<Scalar>& chain, Scalar omega, int& members, int& negatives) {
  for (int attempt = 0; attempt <= Tolerances<Scalar>::count_retries(); ++attempt) {
    const Scalar w = omega * (Scalar(1) + Scalar(attempt) * Tolerances<Scalar>::count_nudge());
    SturmSweep<Scalar> sweep(chain.left(), w);
    for (const auto& e : chain.elements()) {
      sweep.add(e);
      if (!sweep.ok()) break;
    }
    if (sweep.ok()) sweep.finish(chain.right());
    if (sweep.ok()) {
      members = sweep.members();
      negatives = sweep.negatives();
      return true;
    }
  }
  return false;
}

/// omega1 of the search (mode_count_frequency at phi = 1/2), the frequency scale of the floor.
template <class Scalar>
Scalar count_frequency_scale(const BasicChain<Scalar>& chain) {
  return mode_count_frequency(beta_growth(chain), Scalar(0.5));
}

}  // namespace detail

/// \brief The number of natural frequencies of a conservative chain below omega, exactly, from
/// one sweep (Wittrick-Williams: sum of the beams' clamped-clamped counts J0 + the negative
/// pivots of the dynamic stiffness).
///
/// Rigid-body motions (a free or pinned end, a free joint, a free-free chain) are frequencies 0:
/// `zero_modes` gives their number (from the chain's kinematics, not from a pivot sign) and
/// `count` includes them for every omega > 0. The count at omega = 0 is 0.
/// \param chain the arm (any units); must satisfy is_conservative, else status failed with its reason
/// \param omega rad / time, finite and >= 0
/// \return the count with status converged; status failed (count not to be used) when the chain
///   does not qualify, when omega lies below 1e-6 omega1 on a chain with rigid-body motions
///   (their pivots are rounding noise there; omega1 as in find_eigenvalues), or when the
///   stiffness is singular at omega and its neighbours (a massless mechanism).
/// \throws invalid_argument if omega is negative or not finite
template <class Scalar>
NaturalFrequencyCount count_natural_frequencies_below(const BasicChain<Scalar>& chain, Scalar omega) {
  using std::isfinite;
  FLEXARM_CHECK(isfinite(omega) && omega >= Scalar(0), "omega", "must be finite and non-negative (got " << omega << ")");
  NaturalFrequencyCount out;
  const ConservativeCheck check = is_conservative(chain);
  if (!check) {
    out.message = "not a conservative chain: " + check.reason;
    return out;
  }
  out.zero_modes = detail::rigid_body_modes(chain);
  if (omega == Scalar(0)) {
    out.status = Status::converged;
    out.message = "nothing lies below omega = 0";
    return out;
  }
  if (out.zero_modes > 0) {
    const Scalar floor = detail::Tolerances<Scalar>::count_rigid_floor() * detail::count_frequency_scale(chain);
    if (omega < floor) {
      out.message = "omega = " + detail::format_number(omega) + " is below " +
                    detail::format_number(floor) + " (1e-6 of the chain's frequency scale), where the " +
                    std::to_string(out.zero_modes) + " rigid-body motion(s) cannot be told from rounding";
      return out;
    }
  }
  if (!detail::wittrick_williams_count(chain, omega, out.member_count, out.sign_count)) {
    out.message = "the dynamic stiffness is singular at omega = " + detail::format_number(omega) +
                  " and its neighbours: the chain has a part that moves without deforming and without inertia";
    return out;
  }
  out.count = out.member_count + out.sign_count;
  if (out.count < out.zero_modes) {
    out.message = "the count " + std::to_string(out.count) + " is below the chain's " + std::to_string(out.zero_modes) +
                  " rigid-body motions: omega is too close to 0 to resolve them";
    return out;
  }
  out.status = Status::converged;
  return out;
}

/// Options of find_natural_frequencies.
template <class Scalar>
struct NaturalFrequencyOptions {
  /// A root's bracket is narrowed to this relative width (4 eps: the last bits of omega, the
  /// accuracy of the characteristic function's sign change along the axis).
  Scalar relative_tolerance = Scalar(4) * std::numeric_limits<Scalar>::epsilon();
  /// Steps of the bracketed solve (Illinois) per root before the count's bisection takes over.
  int max_iterations = 100;
  /// Doublings of the upper frequency while the count is below n (2^400: far past any chain).
  int max_doublings = 400;
};

/// The first n natural frequencies with their roots s = +-i omega.
template <class Scalar>
struct NaturalFrequencySet {
  /// omega_1 <= omega_2 <= ... (rad/time of the chain's units), with multiplicity, the rigid-body
  /// motions first as 0; n of them, or more when the n-th is repeated, or fewer when the chain
  /// has fewer (a chain without beams).
  std::vector<Scalar> frequencies;
  /// The same as roots: s = +-i omega (two roots at 0 for each rigid-body motion, the double
  /// root of the characteristic function), ordered as RootOrder; `certified` when the count
  /// proves the set complete (the count at `radius` equals the frequencies found below it:
  /// counted_in_disc and found_in_disc are twice those numbers, the roots in |s| < radius).
  RootSet<Scalar> roots;
  int zero_modes = 0;
  /// Flexible frequencies placed by the count alone, with no sign change of D(i omega) in their
  /// interval: a root of even multiplicity, frequencies repeated to the last bits, or the count
  /// off by its rounding at an end of the interval (then the frequency is off by as much, up to
  /// ~1e-6 relative behind very stiff supports). find_eigenvalues refuses the count's result
  /// when there are any and takes the contour; 0 when every frequency is bracketed by D.
  int unbracketed = 0;
  int count_evaluations = 0;           ///< sweeps of the Wittrick-Williams count
  int characteristic_evaluations = 0;  ///< characteristic(chain, i omega): the solves and residuals
};

namespace detail {

/// The search: count at an upper frequency, isolate each root by splitting on the count, solve
/// each isolated root with Illinois on the characteristic's sign along the axis (bisection on
/// the count where that sign does not change).
template <class Scalar>
class NaturalFrequencySearch {
 public:
  NaturalFrequencySearch(const BasicChain<Scalar>& chain, int n, const NaturalFrequencyOptions<Scalar>& options)
      : chain_(chain), n_(n), options_(options) {}

  NaturalFrequencySet<Scalar> run() {
    const ConservativeCheck check = is_conservative(chain_);
    if (!check) {
      fail("not a conservative chain: " + check.reason);
      return std::move(out_);
    }
    out_.zero_modes = rigid_body_modes(chain_);
    for (int k = 0; k < out_.zero_modes; ++k) frequencies_.push_back({Scalar(0), 0});
    floor_ = out_.zero_modes > 0 ? Tolerances<Scalar>::count_rigid_floor() * count_frequency_scale(chain_) : Scalar(0);
    Scalar hi = 0;
    int count_hi = 0;
    if (out_.zero_modes >= n_)
      finish(out_.zero_modes, Scalar(0), true, "");
    else if (upper_bracket(hi, count_hi))
      isolate(hi, count_hi);
    return std::move(out_);
  }

 private:
  struct Found {
    Scalar omega;
    int iterations;
  };
  struct Interval {
    Scalar lo, hi;
    int count_lo, count_hi;
    bool split_evenly;  ///< the last split by the count's spacing was unproductive: bisect
  };

  void fail(const std::string& message) {
    out_.roots.status = Status::failed;
    out_.roots.message = message;
    out_.roots.evaluations = out_.count_evaluations + out_.characteristic_evaluations;
  }

  /// The count at omega; false (and the result's status and message set) when it fails.
  bool count(Scalar omega, int& value) {
    ++out_.count_evaluations;
    int members = 0, negatives = 0;
    if (!wittrick_williams_count(chain_, omega, members, negatives)) {
      fail("the dynamic stiffness is singular at omega = " + detail::format_number(omega) +
             " and its neighbours: the chain has a part that moves without deforming and without inertia");
      return false;
    }
    value = members + negatives;
    return true;
  }

  /// The largest number of natural frequencies a chain without beams can have: one per
  /// inertia (mass or rotary inertia) it carries.
  int finite_spectrum_bound() const {
    int bound = 0;
    for (const auto& e : chain_.elements()) {
      if (std::holds_alternative<BasicBeam<Scalar>>(e)) return -1;  // infinitely many
      if (const auto* m = std::get_if<BasicPointMass<Scalar>>(&e)) bound += (m->mass > 0) + (m->inertia > 0);
      if (const auto* r = std::get_if<BasicRigidBody<Scalar>>(&e)) bound += (r->mass > 0) + (r->inertia > 0);
    }
    return bound;
  }

  /// An omega with count >= n (or the whole spectrum of a chain without beams): from the
  /// search's mode-count estimate, doubled while short.
  bool upper_bracket(Scalar& hi, int& count_hi) {
    const Scalar g = beta_growth(chain_);
    const int bound = finite_spectrum_bound();
    target_ = bound >= 0 ? std::min(n_, bound) : n_;
    if (target_ <= out_.zero_modes) {
      finish(out_.zero_modes, Scalar(0), true, "the chain has no natural frequency besides its rigid-body motions");
      return false;
    }
    hi = g > 0 ? mode_count_frequency(g, Scalar(n_) + Scalar(1)) : Scalar(1);
    hi = std::max(hi, Scalar(2) * floor_);
    for (int k = 0; k <= options_.max_doublings; ++k) {
      if (!count(hi, count_hi)) return false;
      if (count_hi >= target_) return true;
      hi *= Scalar(2);
    }
    fail("the count stayed at " + std::to_string(count_hi) + " below " + std::to_string(target_) + " up to omega = " +
           detail::format_number(hi));
    return false;
  }

  /// Splits [0, hi] on the count until each of the first target_ frequencies has an interval
  /// of its own, solving each as it is isolated (ascending order, so the work stops at target_).
  void isolate(Scalar hi, int count_hi) {
    using std::sqrt;
    std::vector<Interval> stack{{Scalar(0), hi, out_.zero_modes, count_hi, false}};
    while (!stack.empty()) {
      Interval iv = stack.back();
      stack.pop_back();
      if (iv.count_hi == iv.count_lo || iv.count_lo >= target_) continue;
      const int m = iv.count_hi - iv.count_lo;
      if (m == 1 && iv.lo > Scalar(0)) {
        if (!solve(iv)) return;
        if (iv.count_hi >= target_) return finish_isolated(iv);
        continue;
      }
      if (iv.lo > Scalar(0) && iv.hi - iv.lo <= options_.relative_tolerance * iv.hi) {
        // a repeated frequency (m of them within the last bits): the count cannot split it
        for (int k = 0; k < m; ++k) frequencies_.push_back({(iv.lo + iv.hi) / 2, 0});
        unbracketed_ += m;
        if (iv.count_hi >= target_) return finish_isolated(iv);
        continue;
      }
      // split in sqrt(omega), where beam frequencies are about evenly spaced: at 1/m of the way
      // (between the first two if they are even), or halfway after an unproductive split
      const Scalar a = sqrt(iv.lo), b = sqrt(iv.hi);
      const Scalar fraction = iv.split_evenly || m == 1 ? Scalar(0.5) : Scalar(1) / Scalar(m);
      Scalar mid = a + fraction * (b - a);
      mid *= mid;
      if (!(mid > iv.lo && mid < iv.hi)) mid = iv.lo + (iv.hi - iv.lo) / 2;
      if (iv.lo == Scalar(0) && mid < floor_) mid = floor_;  // never below the resolution of rigid motions
      int count_mid = 0;
      if (!count(mid, count_mid)) return;
      if (iv.lo == Scalar(0) && mid == floor_ && count_mid > out_.zero_modes) {
        fail("a natural frequency lies below " + detail::format_number(floor_) +
               " (1e-6 of the chain's frequency scale), where the count cannot tell it from the rigid-body motions");
        return;
      }
      const bool productive = count_mid > iv.count_lo && count_mid < iv.count_hi;
      // upper part first on the stack, so the lower part is processed first
      stack.push_back({mid, iv.hi, count_mid, iv.count_hi, !productive && count_mid == iv.count_lo});
      stack.push_back({iv.lo, mid, iv.count_lo, count_mid, !productive && count_mid == iv.count_hi});
    }
    finish(static_cast<int>(frequencies_.size()), Scalar(0), false, "the count did not isolate the first frequencies");
  }

  /// D(i omega) exp(-g sqrt(omega)), g = beta_growth: real on the axis for a conservative chain
  /// (to rounding) and of the sign of D. Each beam's factors grow like exp(b), b its beta, and
  /// g sqrt(omega) is the sum of those b: divided out, the function stays of order one and
  /// smooth (~cos b for a beam), which false position needs (the normalised mantissa alone
  /// saturates at +-1 away from the roots). The last few values are kept: neighbouring
  /// intervals share their ends.
  Scalar axis_value(Scalar omega) {
    using std::exp;
    using std::sqrt;
    for (const auto& v : cache_)
      if (v.first == omega) return v.second;
    ++out_.characteristic_evaluations;
    const auto d = characteristic_value(chain_, Complex<Scalar>(Scalar(0), omega));
    const Scalar f = d.mantissa.real() * exp(d.log_scale - growth_ * sqrt(omega));
    cache_[next_cache_] = {omega, f};
    next_cache_ = (next_cache_ + 1) % cache_.size();
    return f;
  }

  /// One simple frequency in (lo, hi): a safeguarded false position on the characteristic's
  /// sign change (bracketed_solve); where the sign does not change (or the solve does not
  /// finish), bisection on the count.
  bool solve(const Interval& iv) {
    const Scalar tolerance = options_.relative_tolerance * iv.hi;
    const Scalar flo = axis_value(iv.lo), fhi = axis_value(iv.hi);
    auto changes = [](Scalar a, Scalar b) { return (a < 0) != (b < 0) && a != Scalar(0) && b != Scalar(0); };
    if (changes(flo, fhi)) {
      Scalar root = 0;
      int iterations = 0;
      if (bracketed_solve(iv.lo, iv.hi, flo, fhi, tolerance, root, iterations)) {
        frequencies_.push_back({root, iterations});
        return true;
      }
    }
    // No sign change of D (or the solve did not finish): a root of even multiplicity, or the
    // count off by a little at an end of the interval. The count's pivots are exact only to the
    // rounding of the elimination: where a frequency of the chain nearly coincides with one of a
    // part of it (a soft joint or a stiff support decouples the links) an earlier pivot is near
    // zero and the count's switch moves (measured: 5.6e-10 relative on Fig. 4-1's 15th
    // frequency, 5e-7 between the members of a pair 1e-6 apart behind a 1e12 support). The
    // count's bisection places the root to its own switch, and the root is marked as not
    // bracketed by D (NaturalFrequencySet::unbracketed): find_eigenvalues then takes the contour.
    ++unbracketed_;
    Scalar lo = iv.lo, hi = iv.hi;
    int steps = 0;
    while (hi - lo > tolerance) {
      const Scalar mid = lo + (hi - lo) / 2;
      if (!(mid > lo && mid < hi)) break;
      int c = 0;
      if (!count(mid, c)) return false;
      ++steps;
      if (c > iv.count_lo)
        hi = mid;
      else
        lo = mid;
    }
    frequencies_.push_back({lo + (hi - lo) / 2, steps});
    return true;
  }

  /// Illinois false position on [lo, hi] (f(lo), f(hi) of opposite signs), each point kept at
  /// least `tolerance` inside the bracket (Brent's safeguard): once the iterates converge on
  /// one side, the next lands across the root and the bracket collapses to ~2 tolerance,
  /// instead of waiting for the far end to creep in. Returns the false-position point of the
  /// final bracket.
  bool bracketed_solve(Scalar lo, Scalar hi, Scalar flo, Scalar fhi, Scalar tolerance, Scalar& root, int& iterations) {
    int side = 0;
    for (iterations = 0; iterations < options_.max_iterations; ++iterations) {
      if (hi - lo <= Scalar(2) * tolerance) break;
      Scalar x = (lo * fhi - hi * flo) / (fhi - flo);
      if (!(x > lo && x < hi)) x = lo + (hi - lo) / 2;
      x = std::min(std::max(x, lo + tolerance), hi - tolerance);
      const Scalar fx = axis_value(x);
      if (fx == Scalar(0)) {
        root = x;
        return true;
      }
      // Anderson-Bjorck: when the same end is kept twice, its value is scaled by
      // 1 - f(x) / f(previous x) (the Illinois 1/2 when that is not positive)
      if ((fx < 0) == (flo < 0)) {
        if (side == -1) {
          const Scalar m = Scalar(1) - fx / flo;
          fhi *= m > Scalar(0) ? m : Scalar(0.5);
        }
        lo = x;
        flo = fx;
        side = -1;
      } else {
        if (side == 1) {
          const Scalar m = Scalar(1) - fx / fhi;
          flo *= m > Scalar(0) ? m : Scalar(0.5);
        }
        hi = x;
        fhi = fx;
        side = 1;
      }
    }
    if (hi - lo > Scalar(2) * tolerance) return false;
    root = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(root >= lo && root <= hi)) root = lo + (hi - lo) / 2;
    return true;
  }

  void finish_isolated(const Interval& iv) {
    finish(iv.count_hi, iv.hi, true, "");
  }

  /// The result: the frequencies as roots s = +-i omega with residuals; certified when the count
  /// at `radius` (counted frequencies) equals the number found below it.
  void finish(int counted, Scalar radius, bool complete, const std::string& note) {
    std::sort(frequencies_.begin(), frequencies_.end(), [](const Found& a, const Found& b) { return a.omega < b.omega; });
    std::vector<Root<Scalar>> upper;
    for (const auto& f : frequencies_) {
      out_.frequencies.push_back(f.omega);
      if (f.omega > Scalar(0)) upper.push_back({Complex<Scalar>(Scalar(0), f.omega), Scalar(0), f.iterations});
    }
    // the residual of the upper member (the conjugate's is the same: D(conj s) = conj D(s));
    // the rigid motions' zeros are exact (residual 0)
    for (auto& r : upper) {
      ++out_.characteristic_evaluations;
      r.residual = characteristic(chain_, r.value).relative;
    }
    auto& set = out_.roots;
    set.roots.assign(static_cast<std::size_t>(2 * out_.zero_modes), Root<Scalar>{Complex<Scalar>(0), Scalar(0), 0});
    for (const auto& r : upper) {
      set.roots.push_back({std::conj(r.value), r.residual, r.iterations});
      set.roots.push_back(r);
    }
    std::stable_sort(set.roots.begin(), set.roots.end(), [](const Root<Scalar>& a, const Root<Scalar>& b) {
      return RootOrder<Scalar>::before(a.value, b.value);
    });
    const int found = static_cast<int>(frequencies_.size());
    set.radius = radius;
    set.found_in_disc = 2 * found;
    set.counted_in_disc = 2 * counted;
    set.certified = complete && found == counted;
    set.status = set.certified ? Status::converged : Status::max_iterations;
    set.evaluations = out_.count_evaluations + out_.characteristic_evaluations;
    out_.unbracketed = unbracketed_;
    set.message = set.certified ? "certified: " + std::to_string(found) + " natural frequencies (" +
                                      std::to_string(out_.zero_modes) + " rigid-body) found and counted below omega = " +
                                      detail::format_number(radius)
                                : "not certified: found " + std::to_string(found) + ", counted " + std::to_string(counted);
    if (!note.empty()) set.message += " (" + note + ")";
  }

  const BasicChain<Scalar>& chain_;
  const int n_;
  const NaturalFrequencyOptions<Scalar>& options_;
  int target_ = 0;
  Scalar floor_ = 0;
  Scalar growth_ = beta_growth(chain_);
  std::vector<Found> frequencies_;
  int unbracketed_ = 0;
  std::array<std::pair<Scalar, Scalar>, 4> cache_{};  ///< (omega, axis value); omega 0 is never asked
  std::size_t next_cache_ = 0;
  NaturalFrequencySet<Scalar> out_;
};

}  // namespace detail

/// \brief The first n natural frequencies of a conservative chain, each bracketed and the set
/// certified by the Wittrick-Williams count (no contour).
///
/// Method: an upper frequency where the count reaches n; [0, upper] split on the count (in
/// sqrt(omega), at the spacing the count predicts) until each frequency has an interval of its
/// own; each then solved by Illinois false position on the sign of D(i omega) (real on the
/// axis), falling back to bisection on the count where D's sign does not change (a root of even
/// multiplicity). Repeated frequencies are returned with their multiplicity.
/// \param chain the arm; a chain that is_conservative refuses gives status failed and its reason
/// \param n how many frequencies (rigid-body motions, at 0, included), at least 1
/// \return frequencies and roots (s = +-i omega); certified when the count proves the set complete
/// \throws invalid_argument if n < 1
template <class Scalar>
NaturalFrequencySet<Scalar> find_natural_frequencies(const BasicChain<Scalar>& chain, int n,
                                                     const NaturalFrequencyOptions<Scalar>& options = {}) {
  FLEXARM_CHECK(n >= 1, "n", "must be at least 1 (got " << n << ")");
  return detail::NaturalFrequencySearch<Scalar>(chain, n, options).run();
}


namespace detail {

/// find_eigenvalues of a conservative chain by the count (Certificate::wittrick_williams): the
/// first `count` roots of D(s) by |s|, as the argument-principle search defines them (a
/// conjugate pair cut by `count` completed, zero roots counted with their multiplicity,
/// magnitudes repeated to RootOrder::conjugate_tolerance kept together), certified by the
/// count at a radius halfway between the last root kept and the next, as the contour's.
///
/// The rigid-body motions (rigid_body_modes, from the kinematics) are double roots of D at 0;
/// D(0) is checked to be zero exactly when there are any (the test the contour search uses to
/// look for zero roots, CharacteristicValue::relative below Tolerances::zero_value), so the
/// kinematics and D agree before the count is trusted with them. Status failed (nothing
/// certified, the caller may take the contour) when they do not, when the count fails
/// (find_natural_frequencies: a frequency below the rigid motions' resolution, a massless
/// mechanism) or when the count at the radius disagrees.
template <class Scalar>
RootSet<Scalar> eigenvalues_by_count(const BasicChain<Scalar>& chain, int count) {
  using std::abs;
  using C = Complex<Scalar>;
  RootSet<Scalar> out;
  out.certificate = Certificate::wittrick_williams;
  const int zero_modes = rigid_body_modes(chain);
  const auto at_zero = characteristic(chain, C(0));
  out.evaluations = 1;
  const bool zero_root = at_zero.relative < Tolerances<Scalar>::zero_value() || at_zero.value.mantissa == C(0);
  if (zero_root != (zero_modes > 0)) {
    out.message = "the Wittrick-Williams count cannot certify the roots at s = 0: the chain's kinematics give " +
                  std::to_string(zero_modes) + " rigid-body motion(s) but D(0) is " + (zero_root ? "" : "not ") +
                  "zero (relative " + format_number(at_zero.relative) + ")";
    return out;
  }
  // frequencies: two roots each (+-i omega, or a double zero); one more than needed, for the
  // radius between the last kept and the next; more when the next repeats the last
  const int n = count / 2 + count % 2;
  NaturalFrequencySet<Scalar> set;
  std::size_t k = 0;
  for (int wanted = n + 1, attempt = 0;; wanted *= 2, ++attempt) {
    set = find_natural_frequencies(chain, wanted);
    out.evaluations += set.roots.evaluations;
    if (!set.roots.certified) {
      out.status = set.roots.status == Status::converged ? Status::max_iterations : set.roots.status;
      out.message = "the Wittrick-Williams count did not certify the frequencies: " + set.roots.message;
      return out;
    }
    if (set.unbracketed > 0) {
      out.status = Status::max_iterations;
      out.message = "the Wittrick-Williams count placed " + std::to_string(set.unbracketed) +
                    " frequency(ies) without a sign change of D in its interval (a repeated frequency, or the "
                    "count's rounding near a frequency of a part of the chain): not certified by the count";
      return out;
    }
    const auto& f = set.frequencies;
    k = std::min(static_cast<std::size_t>(n), f.size());
    while (k < f.size() && abs(f[k] - f[k - 1]) <= RootOrder<Scalar>::conjugate_tolerance() * f[k]) ++k;
    // done when a next frequency sets the radius, or the spectrum is finite and all of it came back
    if (k < f.size() || static_cast<int>(f.size()) < wanted) break;
    if (attempt == 3) {
      out.status = Status::max_iterations;
      out.message = "the Wittrick-Williams count: frequency " + std::to_string(n) + " is repeated past frequency " +
                    std::to_string(f.size()) + " (no gap for the certifying radius)";
      return out;
    }
  }
  const auto& f = set.frequencies;
  Scalar radius;
  if (k < f.size())
    radius = (f[k - 1] + f[k]) / 2;
  else  // a finite spectrum, whole: well beyond its largest frequency, as the contour's
    radius = f.back() > Scalar(0) ? Tolerances<Scalar>::count_whole_radius() * f.back() : count_frequency_scale(chain);
  const NaturalFrequencyCount counted = count_natural_frequencies_below(chain, radius);
  ++out.evaluations;
  out.radius = radius;
  out.found_in_disc = 2 * static_cast<int>(k);
  if (counted.status == Status::converged) out.counted_in_disc = 2 * counted.count;
  out.roots.assign(set.roots.roots.begin(), set.roots.roots.begin() + static_cast<std::ptrdiff_t>(2 * k));
  // every root must be one of D to rounding: a root placed by the count alone where D showed no
  // sign change (an even multiplicity, or the count's switch off by more than its window) is
  // refused here, and the caller takes the contour
  for (const auto& r : out.roots)
    if (!(r.residual < Tolerances<Scalar>::count_accepted_residual())) {
      out.status = Status::max_iterations;
      out.message = "the Wittrick-Williams count's root " + format_number(r.value.imag()) + " has residual " +
                    format_number(r.residual) + ", not below " + format_number(Tolerances<Scalar>::count_accepted_residual());
      return out;
    }
  out.certified = out.counted_in_disc && *out.counted_in_disc == out.found_in_disc;
  out.status = out.certified ? Status::converged : Status::max_iterations;
  if (out.certified)
    out.message = "certified by the Wittrick-Williams count: " + std::to_string(2 * k) + " roots (" + std::to_string(k) +
                  " natural frequencies, " + std::to_string(zero_modes) + " rigid-body) found and counted in |s| < " +
                  format_number(radius);
  else
    out.message = "not certified: " + std::to_string(2 * k) + " roots found in |s| < " + format_number(radius) +
                  ", the Wittrick-Williams count gives " +
                  (counted.status == Status::converged ? std::to_string(2 * counted.count) : counted.message);
  return out;
}

}  // namespace detail

}  // namespace flexarm
