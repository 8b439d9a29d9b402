// SPDX-License-Identifier: MIT
/// \file
/// \brief The chain as one boundary-value problem over the states at every station (block form).
///
/// Why: mode shapes (sec. 3.3.3) and forced responses (sec. 3.3.4) need the states themselves,
/// not only det P_h. Solving for them through the product P(s) inherits its cancellation; here
/// every beam is cut into pieces with |beta| <= 1.5 and the unknowns are the states at all cuts,
/// so no matrix entry exceeds cosh(1.5) and partial-pivoting LU is stable (multiple shooting).
/// Rotary joints keep their angle theta as an unknown with the equation k_eff theta - M = tau,
/// so a zero or tiny stiffness is harmless (no 1/k anywhere).
/// Each piece's equations couple only its two end nodes (and its theta), so with the columns in
/// chain order A(s) is a band matrix and is solved by a band LU with the pivots of dense partial
/// pivoting (detail/banded_lu.hpp): O(n) instead of O(n^3) at a few hundred unknowns.
/// The system knows loads and measurement points only as places on the chain; what a sensor or
/// an actuator is belongs to the plant (plant/plant.hpp), which maps them onto these.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/detail/banded_lu.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm::detail {

/// A point of the chain where the state is wanted (sensor) or a load acts (point force):
/// element index and distance from its left end.
template <class Scalar>
struct ChainPoint {
  std::size_t element;
  Scalar position;
};

template <class Scalar>
class BlockSystem {
 public:
  using C = Complex<Scalar>;
  using Matrix = Eigen::Matrix<C, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<C, Eigen::Dynamic, 1>;

  /// Most beam pieces in one system: 4 unknowns each, so the dense complex<double> matrix() (the
  /// SVD fallback of mode shapes; solves use the band) has (4 * 2048)^2 * 16 bytes = 1 GiB
  /// (|beta| up to ~3000, about mode 1000 of a single beam).
  static constexpr int kMaxBeamPieces = 2048;

  struct Piece {
    enum Kind { transfer, joint, load } kind;
    std::size_t element;
    TransferMatrix<Scalar> t;  // for transfer pieces
    C k_eff;                   // for joints
    int joint_unknown = -1;    // index of theta in the unknown vector
  };
  struct Node {
    std::size_t element;  ///< the element this node is the left end of (or chain.size() at the right end)
    Scalar position;      ///< within the element that precedes/contains it
    Scalar z;             ///< arc length from the left end of the chain
    bool station;         ///< an element boundary
  };

  /// The mesh at s: beams cut into pieces with |beta| <= segment_beta_limit and at every point
  /// in `points`; a point force piece (identity with a shear jump) at every point in `loads`.
  BlockSystem(const BasicChain<Scalar>& chain, const C& s, const std::vector<ChainPoint<Scalar>>& points = {},
              const std::vector<ChainPoint<Scalar>>& loads = {})
      : chain_(&chain), s_(s) {
    using std::abs;
    using std::ceil;
    FLEXARM_CHECK(detail::is_finite(s.real()) && detail::is_finite(s.imag()), "s",
                  "must be finite, got " << s.real() << (s.imag() < 0 ? " - " : " + ") << abs(s.imag()) << "i");
    Scalar z = 0;
    int beam_pieces = 0;
    nodes_.push_back({0, 0, 0, true});
    for (std::size_t e = 0; e < chain.size(); ++e) {
      const auto& el = chain.element(e);
      const Scalar length = element_length(el);
      // cut positions inside this element
      std::vector<Scalar> cuts;
      for (const auto& p : points)
        if (p.element == e) cuts.push_back(p.position);
      for (const auto& p : loads)
        if (p.element == e) cuts.push_back(p.position);
      if (const auto* b = std::get_if<BasicBeam<Scalar>>(&el)) {
        const Scalar beta_abs = abs(b->beta(s)), piece_beta = NumericTraits<Scalar>::segment_beta_limit();
        // checked before the cast and the allocation: a huge |beta| overflowed the int piece
        // count and would exhaust memory in the dense matrix
        FLEXARM_CHECK(beta_abs <= piece_beta * Scalar(kMaxBeamPieces - beam_pieces), "s",
                      "the block system at s = " << s.real() << (s.imag() < 0 ? " - " : " + ") << abs(s.imag())
                                                 << "i needs more than " << kMaxBeamPieces << " beam pieces of |beta| <= "
                                                 << piece_beta << " (|beta| = " << beta_abs << " in element " << e
                                                 << "); its dense matrix would pass 1 GiB");
        const Scalar n = std::max(Scalar(1), ceil(beta_abs / piece_beta));
        beam_pieces += static_cast<int>(n);
        for (int k = 1; k < static_cast<int>(n); ++k) cuts.push_back(length * Scalar(k) / n);
      }
      if (const auto* rb = std::get_if<BasicRigidBody<Scalar>>(&el)) cuts.push_back(rb->center_offset);
      cuts.push_back(0);
      cuts.push_back(length);
      std::sort(cuts.begin(), cuts.end());
      cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
      for (std::size_t c = 0; c < cuts.size(); ++c) {
        const Scalar x0 = cuts[c];
        // point loads at x0 act before the span that starts there
        for (std::size_t l = 0; l < loads.size(); ++l)
          if (loads[l].element == e && loads[l].position == x0) {
            load_piece_.push_back(static_cast<int>(pieces_.size()));
            pieces_.push_back({Piece::load, e, TransferMatrix<Scalar>::Identity(), C(0), -1});
            nodes_.push_back({e, x0, z + x0, false});
          }
        if (c + 1 == cuts.size()) break;
        const Scalar x1 = cuts[c + 1];
        pieces_.push_back({Piece::transfer, e, span_matrix(el, x0, x1), C(0), -1});
        nodes_.push_back({e, x1, z + x1, false});
      }
      if (const auto* j = std::get_if<BasicRotaryJoint<Scalar>>(&el)) {
        Piece p{Piece::joint, e, TransferMatrix<Scalar>::Identity(), j->effective_stiffness(s), joint_count_++};
        pieces_.push_back(p);
        nodes_.push_back({e, 0, z, false});
      } else if (length == Scalar(0) && !std::holds_alternative<BasicBeam<Scalar>>(el)) {
        pieces_.push_back({Piece::transfer, e, transfer_matrix(el, s), C(0), -1});
        nodes_.push_back({e, 0, z, false});
      }
      z += length;
      nodes_.back().station = true;
    }
    const int n_state = 4 * static_cast<int>(nodes_.size());
    size_ = n_state + joint_count_;
    for (auto& p : pieces_)
      if (p.kind == Piece::joint) p.joint_unknown = n_state + p.joint_unknown;
    // chain order: node p's states, then the theta of piece p if it is a joint, then node p + 1
    chain_column_.resize(static_cast<std::size_t>(size_));
    int column = 0;
    for (std::size_t n = 0; n < nodes_.size(); ++n) {
      for (int k = 0; k < 4; ++k) chain_column_[4 * n + static_cast<std::size_t>(k)] = column++;
      if (n < pieces_.size() && pieces_[n].kind == Piece::joint)
        chain_column_[static_cast<std::size_t>(pieces_[n].joint_unknown)] = column++;
    }
  }

  int size() const { return size_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Piece>& pieces() const { return pieces_; }
  const C& s() const { return s_; }

  /// The square system matrix A(s), dense: left BC (2 rows), 4 rows per piece (+1 per joint),
  /// right BC. Columns in the public layout (4 node + k, then the joint angles).
  Matrix matrix() const {
    Matrix a = Matrix::Zero(size_, size_);
    for_each_entry([&](int row, int col, const C& value) { a(row, col) += value; });
    return a;
  }

  /// Column of unknown `unknown` (public layout) in the chain order of banded(): every joint's
  /// theta sits between the states of the nodes on either side of it.
  int chain_column(int unknown) const { return chain_column_[static_cast<std::size_t>(unknown)]; }

  /// A(s) with its columns in chain order (chain_column): each piece's rows then touch only
  /// neighbouring columns, so A is banded (at most 5 sub- and 3 super-diagonals).
  BandMatrix<Scalar> banded() const {
    int kl = 0, ku = 0;
    for_each_entry([&](int row, int col, const C&) {
      const int c = chain_column(col);
      kl = std::max(kl, row - c);
      ku = std::max(ku, c - row);
    });
    BandMatrix<Scalar> band(size_, kl, ku);
    for_each_entry([&](int row, int col, const C& value) { band(row, chain_column(col)) += value; });
    return band;
  }

  /// The banded LU of A(s); solve() takes and returns the public layout (theta at the end).
  class Factorization {
   public:
    explicit Factorization(const BlockSystem& sys) : sys_(&sys), lu_(sys.banded()) {}
    /// First exactly zero pivot (A(s) singular to working precision), -1 if none.
    int first_zero_pivot() const { return lu_.first_zero_pivot(); }
    /// det A(s), columns in chain order (BandedLU::determinant).
    ScaledComplex<Scalar> determinant() const { return lu_.determinant(); }
    /// X with A X = B.
    template <class Derived>
    typename Derived::PlainObject solve(const Eigen::MatrixBase<Derived>& b) const {
      // rows are not permuted, so B goes in as it is; the solution comes out in chain order
      typename Derived::PlainObject chain_x = b;
      lu_.solve_in_place(chain_x);
      typename Derived::PlainObject x(b.rows(), b.cols());
      for (int u = 0; u < sys_->size(); ++u) x.row(u) = chain_x.row(sys_->chain_column(u));
      return x;
    }

   private:
    const BlockSystem* sys_;  // for the column order; the system outlives its factorisation
    BandedLU<Scalar> lu_;
  };
  Factorization factorize() const { return Factorization(*this); }

  /// A(s) x.
  Vector multiply(const Vector& x) const {
    Vector y = Vector::Zero(size_);
    for_each_entry([&](int row, int col, const C& value) { y(row) += value * x(col); });
    return y;
  }

  /// max |A_ij|.
  Scalar max_abs_entry() const {
    using std::sqrt;
    // of |A_ij|^2: one sqrt instead of a hypot per entry (the entries stay far inside 1e+-154)
    Scalar largest = 0;
    for_each_entry([&](int, int, const C& value) { largest = std::max(largest, std::norm(value)); });
    return sqrt(largest);
  }

  /// The Frobenius norm of A(s) (Eigen's norm() of matrix()).
  Scalar frobenius_norm() const {
    using std::sqrt;
    Scalar sum = 0;
    for_each_entry([&](int, int, const C& value) { sum += std::norm(value); });
    return sqrt(sum);
  }

  /// Right-hand side for a unit torque across the rotary joint `element` (positive in the sense
  /// of its angle theta).
  Vector joint_torque_input(std::size_t element) const { return input_at(Piece::joint, element, Scalar(0)); }

  /// Right-hand side for a unit lateral force at (element, position), positive in the sense of
  /// w; the point must be one of the `loads` the system was built with.
  Vector point_force_input(std::size_t element, Scalar position) const { return input_at(Piece::load, element, position); }

  /// Adds `value` to A(s)(row, column) (public layout): the entries of a feedback closed around
  /// the chain, u = -K y with y = C x read at the measurement points and u entering as loads
  /// (plant/plant.hpp), which make A(s) + B K C(s). Entries far from the diagonal widen the band.
  void add_coupling(int row, int column, const C& value) { couplings_.push_back({row, column, value}); }

  /// The row of the equation a unit torque across joint `element` enters (k_eff theta - M = tau),
  /// and the row (V_right = V_left - F) and sign of a unit force at a load point: the single
  /// nonzero of joint_torque_input and point_force_input.
  std::pair<int, C> input_entry(typename Piece::Kind kind, std::size_t element, Scalar position) const {
    const Vector b = input_at(kind, element, position);
    for (int row = 0; row < size_; ++row)
      if (b(row) != C(0)) return {row, b(row)};
    return {-1, C(0)};
  }

  /// Index of the node at (element, position): the last node there (after any point load).
  int node_at(std::size_t element, Scalar position) const {
    int found = -1;
    for (std::size_t n = 0; n < nodes_.size(); ++n)
      if (nodes_[n].element == element && nodes_[n].position == position) found = static_cast<int>(n);
    if (found < 0 && position == Scalar(0)) {  // the left end of an element is the previous node
      for (std::size_t n = 0; n < nodes_.size(); ++n)
        if (n + 1 < nodes_.size() && pieces_[n].element == element) return static_cast<int>(n);
    }
    return found;
  }

  /// Index of joint element's theta in the unknowns.
  int joint_unknown(std::size_t element) const {
    for (const auto& p : pieces_)
      if (p.kind == Piece::joint && p.element == element) return p.joint_unknown;
    return -1;
  }

  /// theta of the rotary joint `element` in a solution x.
  C joint_angle(std::size_t element, const Vector& x) const { return x(joint_unknown(element)); }

  /// State component `component` (types.hpp) at (element, position) in a solution x; the point
  /// must be a node (an element end or one of the `points` the system was built with).
  C state_at(std::size_t element, Scalar position, int component, const Vector& x) const {
    return x(4 * node_at(element, position) + component);
  }

  /// T of the part [x0, x1] of an element (x1 > x0).
  TransferMatrix<Scalar> span_matrix(const BasicElement<Scalar>& el, Scalar x0, Scalar x1) const {
    if (const auto* b = std::get_if<BasicBeam<Scalar>>(&el)) return b->piece_transfer_matrix(s_, x1 - x0);
    if (std::holds_alternative<BasicRigidLink<Scalar>>(el)) return BasicRigidLink<Scalar>::matrix(x1 - x0);
    if (const auto* rb = std::get_if<BasicRigidBody<Scalar>>(&el)) {
      // the centre of mass is a cut, so each span is a link; the mass acts at the cut
      const TransferMatrix<Scalar> mass = BasicPointMass<Scalar>{rb->mass, rb->inertia}.transfer_matrix(s_);
      TransferMatrix<Scalar> t = BasicRigidLink<Scalar>::matrix(x1 - x0);
      if (x0 == rb->center_offset) t = t * mass;
      else if (x1 == rb->center_offset && x1 == rb->length) t = mass * t;
      return t;
    }
    return TransferMatrix<Scalar>::Identity();
  }

 private:
  /// The unit right-hand side of a joint torque (kind joint) or a point force (kind load).
  Vector input_at(typename Piece::Kind kind, std::size_t element, Scalar position) const {
    Vector b = Vector::Zero(size_);
    int row = 2;
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      const Piece& pc = pieces_[p];
      if (pc.kind == kind && pc.element == element) {
        if (kind == Piece::joint) b(row + 4) = C(1);                            // k_eff theta - M = tau
        else if (nodes_[p + 1].position == position) b(row + kShear) = C(-1);  // V_right = V_left - F
      }
      row += pc.kind == Piece::joint ? 5 : 4;
    }
    return b;
  }

  /// Calls f(row, column, value) once for every entry of A(s) that is not structurally zero,
  /// columns in the public layout: the one statement of the equations, read by matrix(),
  /// banded(), multiply() and the norms.
  template <class F>
  void for_each_entry(F&& f) const {
    int row = 0;
    for (int c : constrained_states(chain_->left())) f(row++, c, C(1));
    for (std::size_t p = 0; p < pieces_.size(); ++p) {
      const int left = 4 * static_cast<int>(p), right = left + 4;
      const Piece& pc = pieces_[p];
      for (int i = 0; i < 4; ++i) {
        f(row + i, right + i, C(1));
        if (pc.kind == Piece::transfer) {
          for (int k = 0; k < 4; ++k) f(row + i, left + k, -pc.t(i, k));
        } else {
          f(row + i, left + i, C(-1));
        }
      }
      if (pc.kind == Piece::joint) {
        f(row + kPsi, pc.joint_unknown, C(-1));  // psi_right = psi_left + theta
        row += 4;
        f(row, pc.joint_unknown, pc.k_eff);  // k_eff theta - M = tau
        f(row, left + kMoment, C(-1));
        row += 1;
      } else {
        row += 4;
      }
    }
    const int last = 4 * static_cast<int>(pieces_.size());
    for (int c : constrained_states(chain_->right())) f(row++, last + c, C(1));
    for (const auto& e : couplings_) f(e.row, e.column, e.value);
  }

  struct Coupling {
    int row, column;
    C value;
  };

  const BasicChain<Scalar>* chain_;
  C s_;
  std::vector<Piece> pieces_;
  std::vector<Node> nodes_;
  std::vector<int> load_piece_;
  std::vector<int> chain_column_;  // public unknown -> column of banded()
  std::vector<Coupling> couplings_;  // add_coupling's entries, after the chain's own
  int joint_count_ = 0;
  int size_ = 0;
};

}  // namespace flexarm::detail
