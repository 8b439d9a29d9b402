// SPDX-License-Identifier: MIT
/// \file
/// \brief State-feedback pole placement (sec. 4.2): closed-form modal gains or Hessenberg
/// eigenvectors for one input, Kautsky-Nichols-Van Dooren robust assignment for several, and the
/// achieved poles of every result checked against the request.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

/// Sign convention: u = -K x, so the closed loop is dx/dt = (A - B K) x and K places the
/// eigenvalues of A - B K. (The paper writes u = k' x; its k is -K.)
template <class Scalar>
struct PolePlacement {
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic> K;
  /// The largest eigenvalue condition number of the closed loop, max_j kappa_j with
  /// kappa_j = |x_j| |y_j| / |y_j^H x_j| (x_j, y_j right and left eigenvectors of A - B K for
  /// pole j): a perturbation E of A - B K (model error, rounding) moves pole j by about
  /// kappa_j |E|_2. 1 for a normal closed loop; infinite for a defective one (a repeated pole
  /// with fewer independent eigenvectors than its multiplicity, e.g. any repeated pole with one
  /// input) and when no gain was computed (uncontrollable model, rank-deficient B). Computed
  /// from the designed eigenvectors X and X^{-1} (several inputs, general A), from the closed
  /// form (diagonal A, one input), or from an eigen-solve where those are not available. (Until
  /// issue 11 this was the condition number of the controllability matrix for one input;
  /// `ackermann` still reports that one.)
  Scalar condition = std::numeric_limits<Scalar>::infinity();
  Status status = Status::failed;
  int iterations = 0;   ///< KNV sweeps (several inputs); 1 for the direct methods
  std::string warning;  ///< set when the result should not be trusted (and whenever status != converged)
  /// The achieved closed-loop poles, achieved_poles[j] matched to the requested poles[j]
  /// (empty when no gain was computed).
  std::vector<Complex<Scalar>> achieved_poles;
  /// Worst relative error of the achieved poles, max_j |achieved_j - p_j| / max(|p_j|, scale)
  /// (scale: PolePlacementOptions::pole_scale). For a diagonal A with one input it is a bound
  /// (Gerschgorin discs of the closed-loop characteristic polynomial, rounding included); else
  /// it is measured by an eigen-solve of A - B K. Infinite when no gain was computed.
  Scalar pole_error = std::numeric_limits<Scalar>::infinity();
  /// Which method computed K: "modal closed form", "Hessenberg eigenvectors", "KNV",
  /// "square B", "Ackermann".
  std::string method;
};

template <class Scalar>
struct PolePlacementOptions {
  /// Above this closed-loop condition number (PolePlacement::condition) the gains come with a
  /// warning: the placed poles are sensitive to model errors.
  Scalar condition_warning = Scalar(1e8);
  int max_sweeps = 100;  ///< KNV sweeps over the eigenvectors (several inputs)
  /// KNV stops when |det X| (unit eigenvector columns; KNV's measure of robustness) changes by
  /// less than this, relative, over a sweep (scipy's place_poles uses 1e-3). The sweeps only
  /// improve robustness: every sweep places the poles exactly.
  Scalar sweep_tolerance = Scalar(1e-3);
  /// The placement is `converged` only when every achieved pole is within pole_tolerance of its
  /// request, relative to max(|p_j|, scale) (dimensionless; 1e-8 leaves 6 digits above double
  /// rounding for well-conditioned placements).
  Scalar pole_tolerance = Scalar(1e-8);
  /// The floor `scale` of the relative pole error (1/time). 0: 1e-3 times the largest |p_j|
  /// (and 1 when every requested pole is 0), so that a pole near 0 is judged against the size of
  /// the spectrum instead of against itself.
  Scalar pole_scale = Scalar(0);
};

namespace detail {

template <class Scalar>
using PlacementMatrix = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;
template <class Scalar>
using PlacementVector = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>;

template <class Scalar>
Scalar condition_number(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& a) {
  Eigen::JacobiSVD<Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>> svd(a);
  const auto& sv = svd.singularValues();
  return sv(sv.size() - 1) > Scalar(0) ? sv(0) / sv(sv.size() - 1) : std::numeric_limits<Scalar>::infinity();
}

template <class Derived>
bool is_real_matrix(const Eigen::MatrixBase<Derived>& a) {
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      if (a(i, j).imag() != 0) return false;
  return true;
}

/// How many of x[0..len) are not +-0 (NaN counts as nonzero, as for x != 0), and whether any
/// has all exponent bits set (inf or NaN): integer loops that the compiler vectorises, for the
/// O(n^2) checks of a diagonal A.
inline std::uint64_t count_nonzero(const double* __restrict x, Eigen::Index len) {
  std::uint64_t count = 0;
  for (Eigen::Index i = 0; i < len; ++i) {
    std::uint64_t v;
    std::memcpy(&v, x + i, sizeof v);
    count += ((v & 0x7fffffffffffffffULL) + 0x7fffffffffffffffULL) >> 63;  // 1 unless v is +-0
  }
  return count;
}
inline bool any_not_finite(const double* __restrict x, Eigen::Index len) {
  std::uint64_t top = 0;
  for (Eigen::Index i = 0; i < len; ++i) {
    std::uint64_t v;
    std::memcpy(&v, x + i, sizeof v);
    top |= (v & 0x7ff0000000000000ULL) + 0x0010000000000000ULL;  // carries into bit 63 iff the exponent is all ones
  }
  return (top >> 63) != 0;
}

template <class Scalar>
bool is_diagonal_matrix(const PlacementMatrix<Scalar>& a) {
  if constexpr (std::is_same<Scalar, double>::value && std::numeric_limits<double>::is_iec559) {
    // column j's entries as doubles: 2 j n ... 2 (j + 1) n, the diagonal's at 2 (j n + j)
    const double* x = reinterpret_cast<const double*>(a.data());
    const Eigen::Index n = a.rows();
    if (a.cols() != n) return false;
    // nonzero entries of the whole matrix minus those of the diagonal
    std::uint64_t diagonal = 0;
    for (Eigen::Index j = 0; j < n; ++j) diagonal += count_nonzero(x + 2 * (j * n + j), 2);
    return count_nonzero(x, 2 * n * n) == diagonal;
  } else {
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      for (Eigen::Index i = 0; i < a.rows(); ++i)
        if (i != j && a(i, j) != Complex<Scalar>(0)) return false;
    return true;
  }
}

/// a.allFinite(), by the exponent bits for double (an O(n^2) check of every placement's A)
template <class Scalar>
bool all_finite(const PlacementMatrix<Scalar>& a) {
  if constexpr (std::is_same<Scalar, double>::value && std::numeric_limits<double>::is_iec559) {
    return !any_not_finite(reinterpret_cast<const double*>(a.data()), 2 * a.size());
  } else {
    return a.allFinite();
  }
}

/// 1/z without the overflow-guarded library division (the arguments here are differences of
/// poles, far from the range where |z|^2 over- or underflows).
template <class Scalar>
Complex<Scalar> reciprocal(const Complex<Scalar>& z) {
  const Scalar d = z.real() * z.real() + z.imag() * z.imag();
  return {z.real() / d, -z.imag() / d};
}

/// A product of many complex factors kept as mantissa * 2^exponent, so that the n-fold products
/// of the closed-form gains neither over- nor underflow before the end.
template <class Scalar>
struct ScaledProduct {
  Complex<Scalar> mantissa{1, 0};
  int exponent = 0;
  void multiply(const Complex<Scalar>& z) {
    using std::abs;
    mantissa *= z;
    const Scalar size = abs(mantissa.real()) + abs(mantissa.imag());
    constexpr Scalar rescale = Tolerances<Scalar>::product_rescale();
    if (size > rescale || (size < Scalar(1) / rescale && size > Scalar(0))) {
      int e = 0;
      using std::frexp;
      using std::ldexp;
      frexp(size, &e);
      mantissa = {ldexp(mantissa.real(), -e), ldexp(mantissa.imag(), -e)};
      exponent += e;
    }
  }
  Complex<Scalar> value() const {
    using std::ldexp;
    return {ldexp(mantissa.real(), exponent), ldexp(mantissa.imag(), exponent)};
  }
  /// this / other, formed from the mantissas so that neither product needs to be representable
  Complex<Scalar> over(const ScaledProduct& other) const {
    using std::ldexp;
    const Complex<Scalar> q = mantissa / other.mantissa;
    return {ldexp(q.real(), exponent - other.exponent), ldexp(q.imag(), exponent - other.exponent)};
  }
};

/// One factor of every product of `paired_products` (rows begin..end-1): numerator_i *= a_i - u,
/// denominator_i *= a_i - v, with the complex product's formula.
template <class Scalar>
void paired_products_step(int begin, int end, const Scalar* __restrict ar, const Scalar* __restrict ai, Scalar vr,
                          Scalar vi, Scalar ur, Scalar ui, Scalar* __restrict nr, Scalar* __restrict ni,
                          Scalar* __restrict dr, Scalar* __restrict di) {
  for (int i = begin; i < end; ++i) {
    const Scalar zr = ar[i] - ur, zi = ai[i] - ui;
    const Scalar mr = nr[i] * zr - ni[i] * zi, mi = nr[i] * zi + ni[i] * zr;
    nr[i] = mr;
    ni[i] = mi;
    const Scalar gr = ar[i] - vr, gi = ai[i] - vi;
    const Scalar er = dr[i] * gr - di[i] * gi, ei = dr[i] * gi + di[i] * gr;
    dr[i] = er;
    di[i] = ei;
  }
}

/// The n ratios q_i = prod_k (a_i - u(k)) / prod_{k != i} (a_i - a_k), the numerator's factors
/// taken in the order k = i, then k != i ascending, each product a ScaledProduct: the closed-form
/// modal gains (a = l, u = the poles paired to the modes) and the Weierstrass corrections (a =
/// the poles, u = the modes paired to the poles). Returns false when a denominator factor is 0
/// (a_i = a_k).
///
/// The products of all i are formed together (k outer, i inner: independent chains that the
/// processor overlaps and the compiler vectorises, instead of one dependent chain per i) and
/// renormalised every 8 factors instead of after each one. Scaling by powers of two is exact and
/// the division of `ScaledProduct::over` commutes with it, so each q_i is bit-identical to the
/// one-at-a-time products as long as no product leaves the normal range; that is guaranteed when
/// every factor's size (|Re| + |Im|) is at most 2^80 (then 8 factors cannot overflow from below
/// 1e100) and checked afterwards for underflow (a product that fell below 2^-1022 within a block
/// cannot climb back above 2^-462 by its end). Otherwise, and when a product is 0, the products
/// are formed one factor at a time as before.
template <class Scalar, class U>
bool paired_products(const std::vector<Complex<Scalar>>& a, const U& u, Complex<Scalar>* q) {
  using std::abs;
  using std::frexp;
  using std::ldexp;
  using C = Complex<Scalar>;
  const int n = static_cast<int>(a.size());
  const auto one_at_a_time = [&]() {
    for (int i = 0; i < n; ++i) {
      const C ai = a[static_cast<std::size_t>(i)];
      ScaledProduct<Scalar> numerator, denominator;
      numerator.multiply(ai - u(i));
      for (int k = 0; k < n; ++k) {
        if (k == i) continue;
        const C gap = ai - a[static_cast<std::size_t>(k)];
        if (gap == C(0)) return false;
        numerator.multiply(ai - u(k));
        denominator.multiply(gap);
      }
      q[i] = numerator.over(denominator);
    }
    return true;
  };
  Scalar largest = 0;
  for (int i = 0; i < n; ++i) {
    const C ai = a[static_cast<std::size_t>(i)], ui = u(i);
    largest = std::max(largest, std::max(abs(ai.real()) + abs(ai.imag()), abs(ui.real()) + abs(ui.imag())));
  }
  const Scalar factor_bound = ldexp(Scalar(1), 79);  // 2 largest <= 2^80 bounds every factor's size
  constexpr bool double_range =
      (std::numeric_limits<Scalar>::max_exponent >= 1024) && (std::numeric_limits<Scalar>::min_exponent <= -1021);
  // a few products: one at a time (the same results, without the arrays)
  if (n < 8 || !double_range || !(largest <= factor_bound)) return one_at_a_time();
  // structure of arrays: a, u; numerator and denominator mantissas, exponents
  std::vector<Scalar> work(static_cast<std::size_t>(8 * n));
  Scalar* ar = work.data();
  Scalar* ai = ar + n;
  Scalar* ur = ai + n;
  Scalar* ui = ur + n;
  Scalar* nr = ui + n;
  Scalar* ni = nr + n;
  Scalar* dr = ni + n;
  Scalar* di = dr + n;
  std::vector<int> exponent(static_cast<std::size_t>(2 * n), 0);
  for (int i = 0; i < n; ++i) {
    ar[i] = a[static_cast<std::size_t>(i)].real();
    ai[i] = a[static_cast<std::size_t>(i)].imag();
    ur[i] = u(i).real();
    ui[i] = u(i).imag();
    // (1 + 0i) (a_i - u_i), written as the complex product is
    const Scalar zr = ar[i] - ur[i], zi = ai[i] - ui[i];
    nr[i] = Scalar(1) * zr - Scalar(0) * zi;
    ni[i] = Scalar(1) * zi + Scalar(0) * zr;
    dr[i] = 1;
    di[i] = 0;
  }
  const Scalar low = ldexp(Scalar(1), -462);
  // renormalise as ScaledProduct::multiply does (only the moment differs); false: leave this path
  const auto renormalise = [&](Scalar& re, Scalar& im, int& e) {
    const Scalar size = abs(re) + abs(im);
    if (!(size >= low) || !(size <= std::numeric_limits<Scalar>::max())) return false;
    constexpr Scalar rescale = Tolerances<Scalar>::product_rescale();
    if (size > rescale || size < Scalar(1) / rescale) {
      int shift = 0;
      if constexpr (std::is_same<Scalar, double>::value && std::numeric_limits<double>::is_iec559) {
        // frexp and ldexp from the exponent bits (size is normal here): size = f 2^shift with
        // f in [1/2, 1), and re, im times the exact power 2^-shift
        std::uint64_t v;
        std::memcpy(&v, &size, sizeof v);
        const int biased = static_cast<int>((v >> 52) & 0x7ff);
        shift = biased - 1022;
        const std::uint64_t w = static_cast<std::uint64_t>(2045 - biased) << 52;
        double power;
        std::memcpy(&power, &w, sizeof power);
        re *= power;
        im *= power;
      } else {
        frexp(size, &shift);
        re = ldexp(re, -shift);
        im = ldexp(im, -shift);
      }
      e += shift;
    }
    return true;
  };
  for (int k = 0; k < n; ++k) {
    paired_products_step<Scalar>(0, k, ar, ai, ar[k], ai[k], ur[k], ui[k], nr, ni, dr, di);
    paired_products_step<Scalar>(k + 1, n, ar, ai, ar[k], ai[k], ur[k], ui[k], nr, ni, dr, di);
    if (k % 8 == 7 || k == n - 1)
      for (int i = 0; i < n; ++i)
        if (!renormalise(nr[i], ni[i], exponent[static_cast<std::size_t>(i)]) ||
            !renormalise(dr[i], di[i], exponent[static_cast<std::size_t>(n + i)]))
          return one_at_a_time();
  }
  for (int i = 0; i < n; ++i) {
    ScaledProduct<Scalar> numerator, denominator;
    numerator.mantissa = C(nr[i], ni[i]);
    numerator.exponent = exponent[static_cast<std::size_t>(i)];
    denominator.mantissa = C(dr[i], di[i]);
    denominator.exponent = exponent[static_cast<std::size_t>(n + i)];
    q[i] = numerator.over(denominator);
  }
  return true;
}

/// The floor of the relative pole error: PolePlacementOptions::pole_scale.
template <class Scalar>
Scalar pole_error_scale(const std::vector<Complex<Scalar>>& poles, const PolePlacementOptions<Scalar>& options) {
  using std::abs;
  if (options.pole_scale > Scalar(0)) return options.pole_scale;
  Scalar largest = 0;
  for (const auto& p : poles) largest = std::max(largest, abs(p));
  return largest > Scalar(0) ? detail::Tolerances<Scalar>::pole_error_floor() * largest : Scalar(1);
}

/// Each requested pole's index in a one-to-one matching to `values`, chosen greedily by the
/// smallest relative distance first (|value - p_j| / max(|p_j|, scale)). For separated poles
/// this is the nearest-neighbour matching; in general its worst distance bounds the optimal
/// (bottleneck) matching's from above, so an error computed from it is never too optimistic.
template <class Scalar>
std::vector<int> match_poles(const std::vector<Complex<Scalar>>& poles, const std::vector<Complex<Scalar>>& values,
                             Scalar scale) {
  using std::abs;
  const int n = static_cast<int>(poles.size());
  struct Pair {
    Scalar distance;
    int pole, value;
  };
  std::vector<Pair> pairs;
  pairs.reserve(static_cast<std::size_t>(n) * values.size());
  for (int j = 0; j < n; ++j) {
    const Scalar d = std::max(abs(poles[static_cast<std::size_t>(j)]), scale);
    for (int k = 0; k < static_cast<int>(values.size()); ++k)
      pairs.push_back({abs(values[static_cast<std::size_t>(k)] - poles[static_cast<std::size_t>(j)]) / d, j, k});
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<int> match(static_cast<std::size_t>(n), -1);
  std::vector<bool> used(values.size(), false);
  int assigned = 0;
  for (const auto& pair : pairs) {
    if (assigned == n) break;
    if (match[static_cast<std::size_t>(pair.pole)] >= 0 || used[static_cast<std::size_t>(pair.value)]) continue;
    match[static_cast<std::size_t>(pair.pole)] = pair.value;
    used[static_cast<std::size_t>(pair.value)] = true;
    ++assigned;
  }
  return match;
}

/// A one-to-one pairing of the requested poles with `values` (each pole in turn takes the
/// nearest value not yet taken), O(n^2): only used to order the factors of products, where any
/// pairing is correct and a near one keeps the ratios near 1.
template <class Scalar>
void squared_distances(Eigen::Index count, const Scalar* __restrict re, const Scalar* __restrict im, Scalar pr, Scalar pi,
                       Scalar* __restrict d) {
  for (Eigen::Index k = 0; k < count; ++k) {
    const Scalar x = re[k] - pr, y = im[k] - pi;  // std::norm(value_k - p)
    d[k] = x * x + y * y;
  }
}
/// The index that `best = 0; for k: if (d[k] < d[best]) best = k;` finds (the first smallest,
/// d[0] kept when it is NaN), with four independent running minima instead of one chain.
template <class Scalar>
std::size_t first_smallest(std::size_t count, const Scalar* d) {
  std::size_t best = 0;
  Scalar best_distance = d[0];
  if (std::isnan(static_cast<double>(best_distance))) return 0;
  std::size_t lane_best[4] = {0, 0, 0, 0};
  Scalar lane_distance[4];
  for (Scalar& x : lane_distance) x = best_distance;
  std::size_t k = 1;
  for (; k + 4 <= count; k += 4)
    for (std::size_t t = 0; t < 4; ++t) {
      const bool nearer = d[k + t] < lane_distance[t];
      lane_best[t] = nearer ? k + t : lane_best[t];
      lane_distance[t] = nearer ? d[k + t] : lane_distance[t];
    }
  for (; k < count; ++k)
    if (d[k] < lane_distance[0]) {
      lane_best[0] = k;
      lane_distance[0] = d[k];
    }
  // each lane holds its first smallest (or 0 with d[0]); the overall first smallest is the
  // lowest index among the lanes' smallest values
  for (std::size_t t = 0; t < 4; ++t)
    if (lane_distance[t] < best_distance || (lane_distance[t] == best_distance && lane_best[t] < best)) {
      best = lane_best[t];
      best_distance = lane_distance[t];
    }
  return best;
}

template <class Scalar>
std::vector<int> pair_nearest(const std::vector<Complex<Scalar>>& poles, const std::vector<Complex<Scalar>>& values) {
  const std::size_t n = poles.size();
  std::vector<int> pair(n, -1);
  // the values not yet taken, kept in ascending index order (so that a tie goes to the lowest
  // index, as in a scan over all values), their distances computed in one vectorised loop
  const std::size_t count = values.size();
  std::vector<Scalar> work(4 * count);  // one allocation; the indices as Scalars (exact)
  Scalar* re = work.data();
  Scalar* im = re + count;
  Scalar* d = im + count;
  Scalar* index = d + count;
  for (std::size_t k = 0; k < count; ++k) {
    re[k] = values[k].real();
    im[k] = values[k].imag();
    index[k] = Scalar(static_cast<double>(k));
  }
  std::size_t left = count;
  for (std::size_t j = 0; j < n && left > 0; ++j) {
    squared_distances<Scalar>(static_cast<Eigen::Index>(left), re, im, poles[j].real(), poles[j].imag(), d);
    const std::size_t best = first_smallest<Scalar>(left, d);
    pair[j] = static_cast<int>(index[best]);
    // remove entry `best`, keeping the order
    for (std::size_t k = best; k + 1 < left; ++k) {
      re[k] = re[k + 1];
      im[k] = im[k + 1];
      index[k] = index[k + 1];
    }
    --left;
  }
  return pair;
}

/// partner[j]: the index of the conjugate of pole j (itself for a real pole), -1 when the
/// conjugate is not among the poles.
template <class Scalar>
std::vector<int> conjugate_partners(const std::vector<Complex<Scalar>>& poles) {
  using std::abs;
  const int n = static_cast<int>(poles.size());
  std::vector<int> partner(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    const auto& pj = poles[static_cast<std::size_t>(j)];
    if (partner[static_cast<std::size_t>(j)] >= 0) continue;
    if (pj.imag() == Scalar(0)) {
      partner[static_cast<std::size_t>(j)] = j;
      continue;
    }
    for (int k = j + 1; k < n; ++k)
      if (partner[static_cast<std::size_t>(k)] < 0 &&
          abs(poles[static_cast<std::size_t>(k)] - std::conj(pj)) <= Tolerances<Scalar>::requested_conjugate() * abs(pj)) {
        partner[static_cast<std::size_t>(j)] = k;
        partner[static_cast<std::size_t>(k)] = j;
        break;
      }
  }
  return partner;
}

template <class Scalar>
bool conjugate_closed(const std::vector<int>& partner) {
  return std::all_of(partner.begin(), partner.end(), [](int k) { return k >= 0; });
}

/// The achieved poles by an eigen-solve of A - B K, matched to the request.
template <class Scalar>
void achieved_by_eigen_solve(PolePlacement<Scalar>& out, const PlacementMatrix<Scalar>& a,
                             const PlacementMatrix<Scalar>& b, const std::vector<Complex<Scalar>>& poles, Scalar scale) {
  using std::abs;
  Eigen::ComplexEigenSolver<PlacementMatrix<Scalar>> es(a - b * out.K, false);
  out.achieved_poles.clear();
  out.pole_error = std::numeric_limits<Scalar>::infinity();
  if (es.info() != Eigen::Success) return;
  std::vector<Complex<Scalar>> values(static_cast<std::size_t>(es.eigenvalues().size()));
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) values[static_cast<std::size_t>(k)] = es.eigenvalues()(k);
  const std::vector<int> match = match_poles(poles, values, scale);
  out.pole_error = 0;
  for (std::size_t j = 0; j < poles.size(); ++j) {
    const auto& v = values[static_cast<std::size_t>(match[j])];
    out.achieved_poles.push_back(v);
    out.pole_error = std::max(out.pole_error, abs(v - poles[j]) / std::max(abs(poles[j]), scale));
  }
}

/// det N, and bounds used for its rounding error, of a small m x m matrix N (m <= 4) by the
/// Leibniz expansion: `permanent` = sum over permutations of prod |N_{k,s(k)}| (bounds the
/// rounding of the expansion itself) and `cofactor_size`(i, j) = the same sum over the
/// permutations with s(i) = j, leaving out |N_ij| (bounds |d det N / d N_ij|).
template <class Scalar>
void small_determinant(const PlacementMatrix<Scalar>& a, Complex<Scalar>& det, Scalar& permanent,
                       Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& cofactor_size) {
  using std::abs;
  const int m = static_cast<int>(a.rows());
  std::vector<int> s(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) s[static_cast<std::size_t>(i)] = i;
  det = 0;
  permanent = 0;
  cofactor_size.setZero(m, m);
  do {
    int inversions = 0;
    for (int i = 0; i < m; ++i)
      for (int k = i + 1; k < m; ++k)
        if (s[static_cast<std::size_t>(i)] > s[static_cast<std::size_t>(k)]) ++inversions;
    Complex<Scalar> term(inversions % 2 ? -1 : 1, 0);
    Scalar size = 1;
    for (int i = 0; i < m; ++i) {
      term *= a(i, s[static_cast<std::size_t>(i)]);
      size *= abs(a(i, s[static_cast<std::size_t>(i)]));
    }
    det += term;
    permanent += size;
    for (int i = 0; i < m; ++i) {
      Scalar others = 1;
      for (int k = 0; k < m; ++k)
        if (k != i) others *= abs(a(k, s[static_cast<std::size_t>(k)]));
      cofactor_size(i, s[static_cast<std::size_t>(i)]) += others;
    }
  } while (std::next_permutation(s.begin(), s.end()));
}

/// How many of (re_k, im_k), k < count, equal (x, y) exactly.
template <class Scalar>
Scalar count_equal(int count, const Scalar* __restrict re, const Scalar* __restrict im, Scalar x, Scalar y) {
  Scalar equal = 0;  // a count as a Scalar, so that the loop vectorises
  for (int k = 0; k < count; ++k) equal += ((re[k] == x) & (im[k] == y)) ? Scalar(1) : Scalar(0);
  return equal;
}

/// Whether the disc (pr + i pi, r) meets any of the discs (re_k + i im_k, radius_k), k < count.
template <class Scalar>
bool discs_meet(int count, const Scalar* __restrict re, const Scalar* __restrict im, const Scalar* __restrict radius,
                Scalar pr, Scalar pi, Scalar r) {
  Scalar met = 0;  // a count as a Scalar, so that the loop vectorises
  for (int k = 0; k < count; ++k) {
    const Scalar x = pr - re[k], y = pi - im[k], s = r + radius[k];
    met += x * x + y * y <= s * s ? Scalar(1) : Scalar(0);
  }
  return met > Scalar(0);
}

/// One mode i's terms of the one-input sums of `achieved_for_diagonal`, for every pole j
/// (separate arrays, __restrict: a loop the compiler vectorises).
template <class Scalar>
void modal_sums_step(int n, const Scalar* __restrict pr, const Scalar* __restrict pim, const Scalar* __restrict coincide,
                     Scalar lr, Scalar li, Scalar rr, Scalar ri, Scalar rs, Scalar bs, Scalar ks, Scalar* __restrict f1r,
                     Scalar* __restrict f1i, Scalar* __restrict f1s, Scalar* __restrict bx, Scalar* __restrict ky,
                     Scalar* __restrict yxr, Scalar* __restrict yxi, Scalar* __restrict hit) {
  using std::abs;
  for (int j = 0; j < n; ++j) {
    const Scalar dr = pr[j] - lr, di = pim[j] - li;  // d = p_j - l_i
    const Scalar d2 = dr * dr + di * di;
    hit[j] += d2 <= coincide[j] ? Scalar(1) : Scalar(0);
    const Scalar inv2 = Scalar(1) / d2;
    const Scalar vr = dr * inv2, vi = -di * inv2;  // 1 / d
    f1r[j] += rr * vr - ri * vi;                     // += r1_i / d
    f1i[j] += rr * vi + ri * vr;
    // 1/|d| <= (|Re d| + |Im d|) / |d|^2 (within sqrt 2): a bound without a square root
    f1s[j] += rs * (abs(dr) + abs(di)) * inv2;
    bx[j] += bs * inv2;
    ky[j] += ks * inv2;
    const Scalar sr = vr * vr - vi * vi, si = vr * vi + vi * vr;  // 1 / d^2
    yxr[j] += rr * sr - ri * si;                                  // += r1_i / d^2
    yxi[j] += rr * si + ri * sr;
  }
}

/// The achieved poles of a diagonal A = diag(l) with m <= 4 inputs, without an eigen-solve. The
/// closed-loop characteristic polynomial is P(s) = prod_i (s - l_i) det(I + G(s)) with
/// G(s) = K (s I - A)^{-1} B = sum_i K_i B_i / (s - l_i) (one input: 1 + sum_i k_i b_i / (s - l_i)).
/// With the Weierstrass corrections W_j = P(p_j) / prod_{k != j} (p_j - p_k), P(s) is also the
/// characteristic polynomial of diag(p) - W 1^T, so by Gerschgorin every closed-loop pole lies
/// in a disc |s - p_j| <= n |W_j|, and disjoint discs hold one pole each. The rounding errors of
/// evaluating W_j are bounded (first order) and added to the radius. The achieved pole reported
/// is p_j - W_j (one Durand-Kerner step); pole_error is the largest radius (relative). Returns
/// false (nothing certified) when a requested pole coincides with an open-loop eigenvalue or
/// the discs overlap (then the caller falls back to an eigen-solve). One input: `kappa`
/// receives each pole's eigenvalue condition number (eigenvectors x = (A - p I)^{-1} b,
/// y^H = k (A - p I)^{-1}); several inputs leave it as given.
template <class Scalar>
bool achieved_for_diagonal(PolePlacement<Scalar>& out, const PlacementVector<Scalar>& l, const PlacementMatrix<Scalar>& b,
                           const std::vector<Complex<Scalar>>& poles, const std::vector<int>& mode_of_pole, Scalar scale,
                           std::vector<Scalar>& kappa) {
  using std::abs;
  using std::sqrt;
  using C = Complex<Scalar>;
  using RM = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const int n = static_cast<int>(l.size());
  const int m = static_cast<int>(b.cols());
  if (m > 4) return false;
  const Scalar u = NumericTraits<Scalar>::epsilon() / 2;
  const auto gamma = [u](int k) { return Scalar(k) * u / (Scalar(1) - Scalar(k) * u); };
  // products K_ai B_ib per mode i, and their sizes
  std::vector<PlacementMatrix<Scalar>> term(m == 1 ? 0 : static_cast<std::size_t>(n));
  std::vector<RM> term_size(m == 1 ? 0 : static_cast<std::size_t>(n));
  std::vector<C> r1(m == 1 ? static_cast<std::size_t>(n) : 0);
  std::vector<Scalar> r1_size(r1.size()), b_size2(r1.size()), k_size2(r1.size());
  for (int i = 0; i < n; ++i) {
    if (m == 1) {
      r1[static_cast<std::size_t>(i)] = out.K(0, i) * b(i, 0);
      b_size2[static_cast<std::size_t>(i)] = std::norm(b(i, 0));
      k_size2[static_cast<std::size_t>(i)] = std::norm(out.K(0, i));
      r1_size[static_cast<std::size_t>(i)] = sqrt(b_size2[static_cast<std::size_t>(i)] * k_size2[static_cast<std::size_t>(i)]);
    } else {
      term[static_cast<std::size_t>(i)] = out.K.col(i) * b.row(i);
      term_size[static_cast<std::size_t>(i)] = out.K.col(i).cwiseAbs() * b.row(i).cwiseAbs();
    }
  }
  // prod_i (p_j - l_i) / prod_{k != j} (p_j - p_k), the factors paired pole-by-matched-mode so
  // that each ratio stays near 1
  std::vector<C> w(static_cast<std::size_t>(n));  // first these ratios pi_j, then W_j = f_j pi_j
  if (!paired_products<Scalar>(poles, [&](int k) { return C(l(mode_of_pole[static_cast<std::size_t>(k)])); }, w.data()))
    return false;  // a repeated request: no separate discs
  std::vector<Scalar> radius(static_cast<std::size_t>(n));
  if (m == 1) kappa.assign(static_cast<std::size_t>(n), Scalar(0));
  // one input (the hot loop of the design loop's placements): the scalar sums of every pole j,
  // f1_j = 1 + sum_i r1_i / (p_j - l_i), its size bound, |b|^2 and |k|^2 weighted by 1/|d|^2,
  // and yx_j = sum_i r1_i / (p_j - l_i)^2; formed for all j together (i outer: independent
  // sums, each in the order i = 0, 1, ... and with the complex product's formula, so that each
  // is the same number as summed one j at a time)
  // one allocation: 11 n for the sums below, then |p_j| (one input: formed once), then the
  // poles' real and imaginary parts for the disc test
  std::vector<Scalar> sums(static_cast<std::size_t>(m == 1 ? 14 * n : 3 * n));
  Scalar* const pole_size = sums.data() + (m == 1 ? 11 * n : 0);
  Scalar* const parts = pole_size + n;
  if (m == 1) {
    // disjoint parts of `sums`
    Scalar* pr = sums.data();
    Scalar* pim = pr + n;
    Scalar* coincide = pim + n;
    Scalar* f1r = coincide + n;
    Scalar* f1i = f1r + n;
    Scalar* f1s = f1i + n;
    Scalar* bx = f1s + n;
    Scalar* ky = bx + n;
    Scalar* yxr = ky + n;
    Scalar* yxi = yxr + n;
    Scalar* hit = yxi + n;  // > 0: p_j at an open-loop eigenvalue (a count; a Scalar so that the loop vectorises)
    for (int j = 0; j < n; ++j) {
      const C p = poles[static_cast<std::size_t>(j)];
      pr[j] = p.real();
      pim[j] = p.imag();
      pole_size[j] = abs(p);
      coincide[j] = std::norm(Scalar(4) * u * std::max(pole_size[j], scale));
      f1r[j] = 1;
      f1i[j] = f1s[j] = bx[j] = ky[j] = yxr[j] = yxi[j] = hit[j] = 0;
    }
    for (int i = 0; i < n; ++i) {
      const Scalar lr = l(i).real(), li = l(i).imag();
      const Scalar rr = r1[static_cast<std::size_t>(i)].real(), ri = r1[static_cast<std::size_t>(i)].imag();
      const Scalar rs = r1_size[static_cast<std::size_t>(i)], bs = b_size2[static_cast<std::size_t>(i)],
                   ks = k_size2[static_cast<std::size_t>(i)];
      modal_sums_step<Scalar>(n, pr, pim, coincide, lr, li, rr, ri, rs, bs, ks, f1r, f1i, f1s, bx, ky, yxr, yxi, hit);
    }
    for (int j = 0; j < n; ++j)
      if (hit[j] > Scalar(0)) return false;  // p_j at an open-loop eigenvalue
  }
  PlacementMatrix<Scalar> g(m, m);
  RM g_size(m, m), cofactor_size(m, m);
  const Scalar gamma_entry = gamma(n + 4), gamma_expansion = gamma(2 * m + 2), gamma_product = gamma(4 * n + 4);
  for (int j = 0; j < n; ++j) {
    const C p = poles[static_cast<std::size_t>(j)];
    g.setIdentity();
    g_size.setZero();
    Scalar bx = 0, ky = 0;
    C yx(0, 0);
    if (m == 1) {
      const std::size_t at = static_cast<std::size_t>(j), stride = static_cast<std::size_t>(n);
      g(0, 0) = C(sums[3 * stride + at], sums[4 * stride + at]);
      g_size(0, 0) = sums[5 * stride + at];
      bx = sums[6 * stride + at];
      ky = sums[7 * stride + at];
      yx = C(sums[8 * stride + at], sums[9 * stride + at]);
    } else {
      const Scalar coincide = std::norm(Scalar(4) * u * std::max(abs(p), scale));
      for (int i = 0; i < n; ++i) {
        const C d = p - l(i);
        const Scalar d2 = std::norm(d);
        if (d2 <= coincide) return false;  // p_j at an open-loop eigenvalue
        const C inv(d.real() / d2, -d.imag() / d2);
        g += term[static_cast<std::size_t>(i)] * inv;
        g_size += term_size[static_cast<std::size_t>(i)] * (Scalar(1) / sqrt(d2));
      }
    }
    if (m == 1) kappa[static_cast<std::size_t>(j)] = sqrt(bx) * sqrt(ky) / abs(yx);
    C f;
    Scalar permanent;
    if (m == 1) {
      f = g(0, 0);
      permanent = abs(f);
      cofactor_size(0, 0) = 1;
    } else {
      small_determinant<Scalar>(g, f, permanent, cofactor_size);
    }
    // first-order rounding of det(I + G): of each entry of G (n terms), and of the expansion
    // (one input: cofactor 1, the same sum without the 1 x 1 matrices)
    const Scalar f_error = m == 1 ? gamma_entry * g_size(0, 0) + gamma_expansion * permanent
                                  : gamma_entry * (cofactor_size.cwiseProduct(g_size)).sum() + gamma_expansion * permanent;
    const C pi = w[static_cast<std::size_t>(j)];
    w[static_cast<std::size_t>(j)] = f * pi;
    const Scalar w_size = abs(w[static_cast<std::size_t>(j)]);
    const Scalar rounding = Scalar(2) * f_error * abs(pi) + gamma_product * w_size;
    radius[static_cast<std::size_t>(j)] = Scalar(n) * (w_size + rounding);
    if (!detail::is_finite(radius[static_cast<std::size_t>(j)])) return false;
  }
  {
    // disjoint discs: |p_j - p_k| > r_j + r_k for every pair (squared, as std::norm forms them)
    for (int j = 0; j < n; ++j) {
      parts[j] = poles[static_cast<std::size_t>(j)].real();
      parts[n + j] = poles[static_cast<std::size_t>(j)].imag();
    }
    for (int j = 0; j + 1 < n; ++j)
      if (discs_meet<Scalar>(n - j - 1, parts + j + 1, parts + n + j + 1, radius.data() + j + 1, parts[j], parts[n + j],
                             radius[static_cast<std::size_t>(j)]))
        return false;
  }
  out.achieved_poles.resize(static_cast<std::size_t>(n));
  out.pole_error = 0;
  for (int j = 0; j < n; ++j) {
    const C p = poles[static_cast<std::size_t>(j)];
    out.achieved_poles[static_cast<std::size_t>(j)] = p - w[static_cast<std::size_t>(j)];
    const Scalar size = m == 1 ? pole_size[j] : abs(p);
    out.pole_error = std::max(out.pole_error, radius[static_cast<std::size_t>(j)] / std::max(size, scale));
  }
  return true;
}

/// Sets status and warning from the achieved poles: `converged` only when the worst relative
/// error is within options.pole_tolerance; when the achieved poles came from the structured
/// certificate (no eigen-solve), also only when a backward-stable eigen-solve of A - B K could
/// not see them outside the tolerance (n kappa_j eps |A - B K|_F, the first-order effect of
/// rounding A - B K), so that the verdict holds for whoever checks it numerically.
template <class Scalar>
void judge_placement(PolePlacement<Scalar>& out, const std::vector<Complex<Scalar>>& poles,
                     const std::vector<Scalar>& kappa, Scalar closed_norm, bool certified,
                     const PolePlacementOptions<Scalar>& options, Scalar scale) {
  using std::abs;
  out.condition = 0;
  for (Scalar k : kappa) out.condition = std::max(out.condition, k);
  if (kappa.empty()) out.condition = std::numeric_limits<Scalar>::infinity();
  Scalar sensitivity = 0;  // worst predicted rounding effect of an eigen-solve, relative
  if (certified)
    for (std::size_t j = 0; j < poles.size() && j < kappa.size(); ++j)
      sensitivity = std::max(sensitivity, Scalar(static_cast<double>(poles.size())) * kappa[j] *
                                              NumericTraits<Scalar>::epsilon() * closed_norm /
                                              std::max(abs(poles[j]), scale));
  std::ostringstream note;
  if (!(out.pole_error <= options.pole_tolerance)) {
    out.status = Status::failed;
    std::size_t worst = 0;
    Scalar worst_error = -1;
    for (std::size_t j = 0; j < out.achieved_poles.size(); ++j) {
      const Scalar e = abs(out.achieved_poles[j] - poles[j]) / std::max(abs(poles[j]), scale);
      if (e > worst_error) {
        worst_error = e;
        worst = j;
      }
    }
    note << "the achieved poles miss the request by " << static_cast<double>(out.pole_error)
         << " (relative; pole_tolerance " << static_cast<double>(options.pole_tolerance) << ")";
    if (!out.achieved_poles.empty())
      note << ": pole " << worst << " requested " << poles[worst] << ", achieved " << out.achieved_poles[worst];
    note << "; closed-loop condition number " << static_cast<double>(out.condition);
  } else if (!(sensitivity <= options.pole_tolerance)) {
    out.status = Status::failed;
    note << "the poles are placed (error " << static_cast<double>(out.pole_error)
         << ") but so sensitive that rounding A - B K moves them by up to " << static_cast<double>(sensitivity)
         << " (relative; pole_tolerance " << static_cast<double>(options.pole_tolerance)
         << "): closed-loop condition number " << static_cast<double>(out.condition);
  } else {
    out.status = Status::converged;
    if (!kappa.empty() && out.condition > options.condition_warning)
      note << "closed-loop condition number " << static_cast<double>(out.condition)
           << ": the placed poles are sensitive to model errors";
  }
  const std::string text = note.str();
  if (!text.empty()) out.warning = out.warning.empty() ? text : out.warning + "; " + text;
}

/// Gaussian elimination with partial pivoting of an upper Hessenberg H - p I (O(n^2)), applied
/// to the right-hand sides y in place. Returns false when a pivot is below `floor` (H - p I
/// singular to working accuracy).
template <class Scalar>
bool solve_shifted_hessenberg(const PlacementMatrix<Scalar>& h, const Complex<Scalar>& p, PlacementMatrix<Scalar>& y,
                              Scalar floor) {
  using std::abs;
  const Eigen::Index n = h.rows();
  PlacementMatrix<Scalar> u = h;
  u.diagonal().array() -= p;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (abs(u(k + 1, k)) > abs(u(k, k))) {
      u.row(k).tail(n - k).swap(u.row(k + 1).tail(n - k));
      y.row(k).swap(y.row(k + 1));
    }
    if (abs(u(k, k)) <= floor) return false;
    const Complex<Scalar> factor = u(k + 1, k) / u(k, k);
    if (factor != Complex<Scalar>(0)) {
      u.row(k + 1).tail(n - k - 1) -= factor * u.row(k).tail(n - k - 1);
      y.row(k + 1) -= factor * y.row(k);
    }
    u(k + 1, k) = 0;
  }
  if (abs(u(n - 1, n - 1)) <= floor) return false;
  u.template triangularView<Eigen::Upper>().solveInPlace(y);
  return true;
}

/// The unitary similarity A = Q H Q^H to upper Hessenberg form, with Q^H b = beta e_1 for the
/// first column b of `b` when `controller` is set (the controller-Hessenberg form of one
/// input). Done in real arithmetic for real data, so that Q and H are exactly real.
template <class Scalar>
void hessenberg_form(const PlacementMatrix<Scalar>& a, const PlacementMatrix<Scalar>& b, bool controller, bool real_data,
                     PlacementMatrix<Scalar>& h, PlacementMatrix<Scalar>& q) {
  const Eigen::Index n = a.rows();
  auto reduce = [&](const auto& ar, const auto& br, auto& hr, auto& qr_out) {
    using Mat = std::decay_t<decltype(hr)>;
    Mat q0 = Mat::Identity(n, n);
    if (controller) {
      Eigen::HouseholderQR<Mat> qr(br.col(0));
      q0 = qr.householderQ() * Mat::Identity(n, n);
    }
    const Mat a1 = q0.adjoint() * ar * q0;
    if (n <= 2) {
      hr = a1;
      qr_out = q0;
      return;
    }
    Eigen::HessenbergDecomposition<Mat> hd(a1);
    hr = hd.matrixH();
    qr_out = q0 * Mat(hd.matrixQ());
  };
  if (real_data) {
    using RMat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
    RMat hr, qr;
    reduce(RMat(a.real()), RMat(b.real()), hr, qr);
    h = hr.template cast<Complex<Scalar>>();
    q = qr.template cast<Complex<Scalar>>();
  } else {
    reduce(a, b, h, q);
  }
  // exact zeros below the subdiagonal (the reduction leaves rounding-level entries there)
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) h(i, j) = 0;
}

}  // namespace detail

/// Ackermann's formula, k' = e_n' P^{-1} phi(A) with P = [b, Ab, ..., A^{n-1} b] and phi the
/// desired characteristic polynomial: the Bass-Gura formula of sec. 4.2 in closed form. Kept
/// for comparison only: its error grows like cond(P) * eps, and cond(P) grows exponentially
/// with the order (1e20 for a 10-state modal model, issue 11), so beyond ~8 states it places the
/// poles wrongly. `condition` here is cond(P); the achieved poles come from an eigen-solve.
template <class Scalar>
PolePlacement<Scalar> ackermann(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& a,
                                const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& b,
                                const std::vector<Complex<Scalar>>& poles, const PolePlacementOptions<Scalar>& options = {}) {
  using M = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>;
  const int n = static_cast<int>(a.rows());
  FLEXARM_CHECK(a.cols() == n && b.size() == n, "A, b", "A must be n x n and b of length n");
  FLEXARM_CHECK(static_cast<int>(poles.size()) == n, "poles", "need " << n << " poles, got " << poles.size());
  PolePlacement<Scalar> out;
  out.method = "Ackermann";
  M p(n, n);
  p.col(0) = b;
  for (int k = 1; k < n; ++k) p.col(k) = a * p.col(k - 1);
  const Scalar cond = detail::condition_number<Scalar>(p);
  if (!detail::is_finite(cond)) {
    out.warning = "the model is not controllable from this input (singular controllability matrix)";
    return out;
  }
  M phi = M::Identity(n, n);
  for (const auto& pole : poles) phi = phi * (a - pole * M::Identity(n, n));
  Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> e = Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>::Zero(n);
  e(n - 1) = 1;
  const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1> q = p.transpose().fullPivLu().solve(e);
  out.K = (phi.transpose() * q).transpose();
  out.iterations = 1;
  const Scalar scale = detail::pole_error_scale(poles, options);
  detail::achieved_by_eigen_solve<Scalar>(out, a, M(b), poles, scale);
  detail::judge_placement<Scalar>(out, poles, {}, 0, false, options, scale);
  out.condition = cond;
  return out;
}

namespace detail {

/// One input, A = diag(l): the closed form k_i b_i = prod_j (l_i - p_j) / prod_{j != i}
/// (l_i - l_j) (partial fractions of prod (s - p_j) / prod (s - l_i)), O(n^2).
template <class Scalar>
PolePlacement<Scalar> place_modal_single_input(const PlacementMatrix<Scalar>& a, const PlacementVector<Scalar>& b,
                                               const std::vector<Complex<Scalar>>& poles,
                                               const PolePlacementOptions<Scalar>& options) {
  using std::abs;
  using C = Complex<Scalar>;
  const int n = static_cast<int>(a.rows());
  PolePlacement<Scalar> out;
  out.method = "modal closed form";
  out.iterations = 1;
  const PlacementVector<Scalar> l = a.diagonal();
  // a repeated eigenvalue at all? (a vectorised count; the messages below name the first)
  bool repeated = n < 8;  // a few modes: the direct comparisons below
  if (!repeated) {
    std::vector<Scalar> parts(static_cast<std::size_t>(2 * n));
    for (int i = 0; i < n; ++i) {
      parts[static_cast<std::size_t>(i)] = l(i).real();
      parts[static_cast<std::size_t>(n + i)] = l(i).imag();
    }
    for (int i = 0; i + 1 < n && !repeated; ++i)
      repeated = count_equal<Scalar>(n - i - 1, parts.data() + i + 1, parts.data() + n + i + 1,
                                     parts[static_cast<std::size_t>(i)], parts[static_cast<std::size_t>(n + i)]) > 0;
  }
  for (int i = 0; i < n; ++i) {
    if (b(i) == C(0)) {
      std::ostringstream s;
      s << "mode " << i << " (eigenvalue " << l(i) << ") is not controllable from this input (b[" << i
        << "] = 0): its eigenvalue condition number is infinite and the poles cannot be placed";
      out.warning = s.str();
      return out;
    }
    for (int k = i + 1; k < n && repeated; ++k)
      if (l(i) == l(k)) {
        std::ostringstream s;
        s << "modes " << i << " and " << k << " share the eigenvalue " << l(i)
          << ": with one input a repeated eigenvalue of a diagonal A is not controllable (condition number infinite)";
        out.warning = s.str();
        return out;
      }
  }
  // pair each requested pole with an open-loop eigenvalue (nearest first) so that the ratios
  // (l_i - p_j) / (l_i - l_j) of the products stay near 1
  std::vector<C> lv(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) lv[static_cast<std::size_t>(i)] = l(i);
  const Scalar scale = pole_error_scale(poles, options);
  const std::vector<int> mode_of_pole = pair_nearest(poles, lv);
  std::vector<int> pole_of_mode(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) pole_of_mode[static_cast<std::size_t>(mode_of_pole[static_cast<std::size_t>(j)])] = j;
  out.K.resize(1, n);
  {
    // k_i b_i = (l_i - p_(i)) prod_{k != i} (l_i - p_(k)) / (l_i - l_k), p_(k) the pole paired to mode k
    C* ratio = out.K.data();  // 1 x n: contiguous
    paired_products<Scalar>(
        lv, [&](int k) { return poles[static_cast<std::size_t>(pole_of_mode[static_cast<std::size_t>(k)])]; }, ratio);
    for (int i = 0; i < n; ++i) out.K(0, i) = ratio[i] / b(i);  // the modes are distinct (checked above)
  }
  if (!out.K.allFinite()) {
    out.warning = "the modal gains overflow: the open-loop eigenvalues are too close for one input to separate them";
    return out;
  }
  if (is_real_matrix(a) && is_real_matrix(b) && conjugate_closed<Scalar>(conjugate_partners(poles)))
    out.K = out.K.real().template cast<C>();
  std::vector<Scalar> kappa;
  if (achieved_for_diagonal<Scalar>(out, l, PlacementMatrix<Scalar>(b), poles, mode_of_pole, scale, kappa)) {
    // |A - b k|_F^2 = |b|^2 |k|^2 with the diagonal's |b_i k_i|^2 replaced by |l_i - b_i k_i|^2
    Scalar closed2 = b.squaredNorm() * out.K.squaredNorm();
    for (int i = 0; i < n; ++i) closed2 += std::norm(l(i) - b(i) * out.K(0, i)) - std::norm(b(i) * out.K(0, i));
    using std::sqrt;
    const std::string before = out.warning;
    judge_placement<Scalar>(out, poles, kappa, sqrt(std::max(closed2, Scalar(0))), true, options, scale);
    if (out.status == Status::converged) return out;
    out.warning = before;  // not confirmed by the certificate: the eigen-solve decides
  }
  achieved_by_eigen_solve<Scalar>(out, a, PlacementMatrix<Scalar>(b), poles, scale);
  kappa.clear();
  Eigen::ComplexEigenSolver<PlacementMatrix<Scalar>> es(a - b * out.K, true);
  if (es.info() == Eigen::Success) {
    Eigen::PartialPivLU<PlacementMatrix<Scalar>> lu(es.eigenvectors());
    const PlacementMatrix<Scalar> left = lu.inverse();
    const Scalar huge = Scalar(1) / NumericTraits<Scalar>::epsilon();
    for (int j = 0; j < n; ++j) {
      const Scalar k = es.eigenvectors().col(j).norm() * left.row(j).norm();
      kappa.push_back(detail::is_finite(k) && k < huge ? k : std::numeric_limits<Scalar>::infinity());
    }
  }
  judge_placement<Scalar>(out, poles, kappa, Scalar(0), false, options, scale);
  return out;
}

/// One input, general A: in the controller-Hessenberg form Q^H A Q = H, Q^H b = beta e_1, the
/// null vector z = (omega, x) of [beta e_1, H - p I] is found by one triangular solve (its first
/// n columns are upper triangular with the diagonal beta, h_21, ..., h_n,n-1: nonzero exactly
/// when (A, b) is controllable), also when p is an eigenvalue of A. Then (H - b~ K~) x = p x
/// with K~ x = -omega; a repeated pole takes the next vector of a Jordan chain. K~ X = -omega'
/// is one linear solve, K = K~ Q^H. O(n^3).
template <class Scalar>
PolePlacement<Scalar> place_hessenberg_single_input(const PlacementMatrix<Scalar>& a, const PlacementVector<Scalar>& b,
                                                    const std::vector<Complex<Scalar>>& poles,
                                                    const PolePlacementOptions<Scalar>& options) {
  using std::abs;
  using C = Complex<Scalar>;
  using M = PlacementMatrix<Scalar>;
  using V = PlacementVector<Scalar>;
  const int n = static_cast<int>(a.rows());
  PolePlacement<Scalar> out;
  out.method = "Hessenberg eigenvectors";
  out.iterations = 1;
  const bool real_data = is_real_matrix(a) && is_real_matrix(b);
  M h, q;
  hessenberg_form<Scalar>(a, M(b), true, real_data, h, q);
  const V bt = q.adjoint() * b;
  const Scalar floor = Scalar(n) * NumericTraits<Scalar>::epsilon() * std::max(a.norm(), b.norm());
  {
    // the diagonal of the triangular part: beta, h_21, ..., h_n,n-1
    if (abs(bt(0)) <= floor) {
      out.warning = "b = 0: the model is not controllable from this input (condition number infinite)";
      return out;
    }
    for (int k = 0; k + 1 < n; ++k)
      if (abs(h(k + 1, k)) <= floor) {
        std::ostringstream s;
        s << "the model is not controllable from this input: its controllable subspace has dimension " << k + 1
          << " of " << n << " (controller-Hessenberg subdiagonal h(" << k + 1 << "," << k
          << ") = 0; condition number infinite)";
        out.warning = s.str();
        return out;
      }
  }
  const Scalar scale = pole_error_scale(poles, options);
  M x(n, n);
  V omega(n);
  M t(n, n);
  bool defective = false;
  for (int j = 0; j < n; ++j) {
    const C p = poles[static_cast<std::size_t>(j)];
    // the previous occurrence of this pole, if any: then the next Jordan-chain vector
    int previous = -1;
    for (int k = j - 1; k >= 0; --k)
      if (abs(poles[static_cast<std::size_t>(k)] - p) <= Scalar(4) * NumericTraits<Scalar>::epsilon() * std::max(abs(p), scale)) {
        previous = k;
        break;
      }
    t.setZero();
    t(0, 0) = bt(0);
    t.rightCols(n - 1) = h.leftCols(n - 1);
    for (int k = 0; k + 1 < n; ++k) t(k, k + 1) -= p;
    V z(n + 1);
    if (previous < 0) {
      V rhs = -h.col(n - 1);
      rhs(n - 1) += p;
      z.head(n) = t.template triangularView<Eigen::Upper>().solve(rhs);
      z(n) = 1;
    } else {
      defective = true;
      z.head(n) = t.template triangularView<Eigen::Upper>().solve(x.col(previous));
      z(n) = 0;
    }
    const Scalar size = z.tail(n).norm();
    if (!(size > Scalar(0)) || !detail::is_finite(size)) {
      out.warning = "the closed-loop eigenvector of a requested pole overflows: the placement is too ill-conditioned";
      return out;
    }
    omega(j) = z(0) / size;
    x.col(j) = z.tail(n) / size;
  }
  Eigen::PartialPivLU<M> lu(x.transpose());
  const M kt = lu.solve(-omega).transpose();  // K~ X = -omega', i.e. X^T K~^T = -omega
  out.K = kt * q.adjoint();
  if (!out.K.allFinite()) {
    out.warning = "the closed-loop eigenvectors are dependent: the poles cannot be placed with this input";
    return out;
  }
  if (real_data && conjugate_closed<Scalar>(conjugate_partners(poles))) out.K = out.K.real().template cast<C>();
  achieved_by_eigen_solve<Scalar>(out, a, M(b), poles, scale);
  std::vector<Scalar> kappa;
  if (defective) {
    kappa.assign(static_cast<std::size_t>(n), std::numeric_limits<Scalar>::infinity());
    out.warning = "a repeated pole with one input: the closed loop has a Jordan block there (condition number "
                  "infinite), and rounding moves its poles by about eps^(1/multiplicity)";
  } else {
    const M left = lu.inverse();  // (X^T)^{-1}: its columns are the rows of X^{-1}
    for (int j = 0; j < n; ++j) kappa.push_back(left.col(j).norm());  // |x_j| = 1
  }
  judge_placement<Scalar>(out, poles, kappa, 0, false, options, scale);
  return out;
}

}  // namespace detail

/// State-feedback pole placement for one input (sec. 4.2): k with eig(A - b k) = poles.
/// A diagonal A (the modal models of the design loop) takes the closed form in modal
/// coordinates, k_i b_i = prod_j (l_i - p_j) / prod_{j != i} (l_i - l_j), and its achieved poles
/// are certified without an eigen-solve; any other A the eigenvector method in
/// controller-Hessenberg form. Both are accurate at any order (unlike Ackermann's formula, see
/// `ackermann`). An uncontrollable mode (b_i = 0) gives status `failed` with the mode named.
template <class Scalar>
PolePlacement<Scalar> place_poles_single_input(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& a,
                                               const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, 1>& b,
                                               const std::vector<Complex<Scalar>>& poles,
                                               const PolePlacementOptions<Scalar>& options = {}) {
  const int n = static_cast<int>(a.rows());
  FLEXARM_CHECK(a.cols() == n && b.size() == n, "A, b", "A must be n x n and b of length n");
  FLEXARM_CHECK(n >= 1, "A", "needs at least one state");
  FLEXARM_CHECK(static_cast<int>(poles.size()) == n, "poles", "need " << n << " poles, got " << poles.size());
  for (const auto& p : poles) FLEXARM_CHECK(detail::is_finite(std::abs(p)), "poles", "must be finite");
  // a diagonal A has exact zeros off the diagonal: only its diagonal needs the finiteness check
  const bool diagonal = detail::is_diagonal_matrix<Scalar>(a);
  FLEXARM_CHECK((diagonal ? a.diagonal().allFinite() : detail::all_finite<Scalar>(a)) && b.allFinite(), "A, b",
                "must be finite");
  if (diagonal) return detail::place_modal_single_input<Scalar>(a, b, poles, options);
  return detail::place_hessenberg_single_input<Scalar>(a, b, poles, options);
}

namespace detail {

/// The independent combinations of B's columns when they are fewer than its columns: V_r (m x r)
/// of B = U S V^H, r = rank B (singular values above n eps times the largest, as in the KNV
/// check), or nothing when B has full column rank or is zero. The combinations are real when
/// B's rows come in conjugate pairs (a real system, or the complex modal form of one): then
/// B^H B = Re(B^H B) = [Re B; Im B]^T [Re B; Im B], and the real SVD of the stacked matrix has B's
/// singular values and real right singular vectors, so that gains spread back with them stay
/// real in physical coordinates.
template <class Scalar>
std::optional<PlacementMatrix<Scalar>> independent_inputs(const PlacementMatrix<Scalar>& b) {
  using R = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const int n = static_cast<int>(b.rows()), m = static_cast<int>(b.cols());
  const Scalar eps = NumericTraits<Scalar>::epsilon();
  const PlacementMatrix<Scalar> gram = b.adjoint() * b;
  // rounding leaves an imaginary part of a few eps |B|^2 in a conjugate-paired Gram matrix
  const bool real_gram = gram.imag().norm() <= Scalar(64) * Scalar(n) * eps * gram.norm();
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> sv;
  PlacementMatrix<Scalar> v;
  if (real_gram) {
    R stacked(2 * n, m);
    stacked << b.real(), b.imag();
    Eigen::JacobiSVD<R> svd(stacked, Eigen::ComputeThinV);
    sv = svd.singularValues();
    v = svd.matrixV().template cast<Complex<Scalar>>();
  } else {
    Eigen::JacobiSVD<PlacementMatrix<Scalar>> svd(b, Eigen::ComputeThinV);
    sv = svd.singularValues();
    v = svd.matrixV();
  }
  int r = 0;
  while (r < m && sv(r) > Scalar(n) * eps * sv(0)) ++r;
  if (r == 0 || r == m) return std::nullopt;
  return PlacementMatrix<Scalar>(v.leftCols(r));
}

/// B square and invertible: any eigenvector basis works; X = I (or, for real data and
/// conjugate-closed poles, the 2x2 real blocks [sigma, omega; -omega, sigma], whose
/// eigenvectors are orthonormal) gives the closed loop M with cond X = 1, K = B^{-1} (A - M).
template <class Scalar>
PolePlacement<Scalar> place_square(const PlacementMatrix<Scalar>& a, const PlacementMatrix<Scalar>& b,
                                   const std::vector<Complex<Scalar>>& poles, const PolePlacementOptions<Scalar>& options) {
  using C = Complex<Scalar>;
  using M = PlacementMatrix<Scalar>;
  const int n = static_cast<int>(a.rows());
  PolePlacement<Scalar> out;
  out.method = "square B";
  out.iterations = 1;
  Eigen::FullPivLU<M> lu(b);
  lu.setThreshold(Scalar(n) * NumericTraits<Scalar>::epsilon());
  if (!lu.isInvertible()) {
    out.warning = "B is square but singular (does not have full column rank)";
    return out;
  }
  const std::vector<int> partner = conjugate_partners(poles);
  const bool real_data = is_real_matrix(a) && is_real_matrix(b);
  M closed = M::Zero(n, n);
  if (real_data && conjugate_closed<Scalar>(partner)) {
    std::vector<bool> done(static_cast<std::size_t>(n), false);
    for (int j = 0; j < n; ++j) {
      if (done[static_cast<std::size_t>(j)]) continue;
      const int k = partner[static_cast<std::size_t>(j)];
      const C p = poles[static_cast<std::size_t>(j)];
      if (k == j) {
        closed(j, j) = p.real();
      } else {
        const Scalar w = p.imag();
        closed(j, j) = closed(k, k) = p.real();
        closed(j, k) = w;
        closed(k, j) = -w;
        done[static_cast<std::size_t>(k)] = true;
      }
      done[static_cast<std::size_t>(j)] = true;
    }
  } else {
    for (int j = 0; j < n; ++j) closed(j, j) = poles[static_cast<std::size_t>(j)];
  }
  out.K = lu.solve(a - closed);
  if (real_data && conjugate_closed<Scalar>(partner)) out.K = out.K.real().template cast<C>();
  const Scalar scale = pole_error_scale(poles, options);
  achieved_by_eigen_solve<Scalar>(out, a, b, poles, scale);
  // a repeated pole still has n independent (orthonormal) eigenvectors here: kappa = 1
  judge_placement<Scalar>(out, poles, std::vector<Scalar>(static_cast<std::size_t>(n), Scalar(1)), 0, false, options,
                          scale);
  return out;
}

/// For KNV: an orthonormal basis Q (n x d) of S = {x : (H - p I) x in range(B)}, the allowed
/// closed-loop eigenvectors for pole p, with W (m x d) such that (H - p I) Q = B W (so x = Q a
/// needs K x = W a).
template <class Scalar>
struct EigenvectorSpace {
  PlacementMatrix<Scalar> basis, input;
};

template <class Scalar>
EigenvectorSpace<Scalar> eigenvector_space(const PlacementMatrix<Scalar>& h, const PlacementMatrix<Scalar>& b,
                                           const Complex<Scalar>& p, bool diagonal, Scalar floor) {
  using std::abs;
  using M = PlacementMatrix<Scalar>;
  const Eigen::Index n = h.rows(), m = b.cols();
  EigenvectorSpace<Scalar> s;
  // S = range((H - p I)^{-1} B) when p is not an eigenvalue of H
  M y = b;
  bool regular = true;
  if (diagonal) {
    for (Eigen::Index i = 0; i < n && regular; ++i) {
      const Complex<Scalar> d = h(i, i) - p;
      if (std::norm(d) <= floor * floor)
        regular = false;
      else
        y.row(i) *= reciprocal(d);
    }
  } else {
    regular = solve_shifted_hessenberg<Scalar>(h, p, y, floor);
  }
  if (regular) {
    // Y = Q R by Gram-Schmidt with one reorthogonalisation (O(n m^2), stable for these few
    // columns); then (H - p I) Q = B R^{-1}
    M r = M::Zero(m, m);
    s.basis = y;
    bool independent = true;
    for (Eigen::Index c = 0; c < m && independent; ++c) {
      for (int pass = 0; pass < 2; ++pass)
        for (Eigen::Index k = 0; k < c; ++k) {
          const Complex<Scalar> proj = s.basis.col(k).dot(s.basis.col(c));
          r(k, c) += proj;
          s.basis.col(c) -= proj * s.basis.col(k);
        }
      const Scalar size = s.basis.col(c).norm();
      independent = size > Scalar(0) && detail::is_finite(size);
      r(c, c) = size;
      if (independent) s.basis.col(c) /= size;
    }
    if (independent) {
      s.input = r.template triangularView<Eigen::Upper>().solve(M::Identity(m, m));
      if (s.input.allFinite()) return s;
    }
  }
  // p at (or next to) an eigenvalue: the null space of [H - p I, -B] by a rank-revealing QR of
  // its adjoint, O(n^3) for this pole only
  M stacked(n, n + m);
  stacked.leftCols(n) = h;
  stacked.leftCols(n).diagonal().array() -= p;
  stacked.rightCols(m) = -b;
  Eigen::ColPivHouseholderQR<M> cqr(stacked.adjoint());
  cqr.setThreshold(Scalar(n + m) * NumericTraits<Scalar>::epsilon());
  const Eigen::Index rank = cqr.rank();
  const M full = cqr.householderQ() * M::Identity(n + m, n + m);
  const M null = full.rightCols(n + m - rank);
  Eigen::HouseholderQR<M> xqr(null.topRows(n));
  const Eigen::Index d = null.cols();
  s.basis = xqr.householderQ() * M::Identity(n, d);
  const M r = xqr.matrixQR().topRows(d).template triangularView<Eigen::Upper>();
  s.input = r.transpose().template triangularView<Eigen::Lower>().solve(null.bottomRows(m).transpose()).transpose();
  return s;
}

/// For a diagonal A that is not real: the involution sigma of the states with
/// a_{sigma(i)} = conj(a_i) and B's row sigma(i) = conj(row i) (exactly; a real mode with a real
/// row is its own partner), the structure of a modal model of real dynamics in complex modal
/// coordinates; empty when A, B do not have it.
template <class Scalar>
std::vector<int> conjugate_state_pairs(const PlacementMatrix<Scalar>& a, const PlacementMatrix<Scalar>& b) {
  const int n = static_cast<int>(a.rows());
  std::vector<int> sigma(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (sigma[static_cast<std::size_t>(i)] >= 0) continue;
    for (int k = i; k < n; ++k)
      if (sigma[static_cast<std::size_t>(k)] < 0 && a(k, k) == std::conj(a(i, i)) && b.row(k) == b.row(i).conjugate()) {
        sigma[static_cast<std::size_t>(i)] = k;
        sigma[static_cast<std::size_t>(k)] = i;
        break;
      }
    if (sigma[static_cast<std::size_t>(i)] < 0) return {};
  }
  return sigma;
}

/// out0 = G d0, out1 = G d1 for a column-major n x n G (one pass over G, a loop the compiler
/// vectorises; Eigen's general product would repack G for each of these n x 2 products).
template <class Scalar>
void times_two_vectors(Eigen::Index n, const Scalar* __restrict g, const Scalar* __restrict d0, const Scalar* __restrict d1,
                       Scalar* __restrict out0, Scalar* __restrict out1) {
  for (Eigen::Index i = 0; i < n; ++i) out0[i] = out1[i] = 0;
  Eigen::Index l = 0;
  for (; l + 2 <= n; l += 2) {  // two columns per pass: half the traffic of the accumulators
    const Scalar* __restrict first = g + l * n;
    const Scalar* __restrict second = first + n;
    const Scalar a0 = d0[l], a1 = d0[l + 1], b0 = d1[l], b1 = d1[l + 1];
    for (Eigen::Index i = 0; i < n; ++i) {
      out0[i] += first[i] * a0 + second[i] * a1;
      out1[i] += first[i] * b0 + second[i] * b1;
    }
  }
  for (; l < n; ++l) {
    const Scalar* __restrict column = g + l * n;
    const Scalar a = d0[l], b = d1[l];
    for (Eigen::Index i = 0; i < n; ++i) {
      out0[i] += column[i] * a;
      out1[i] += column[i] * b;
    }
  }
}

/// G -= u0 r0 + u1 r1 (outer products; column-major n x n G, one pass).
template <class Scalar>
void subtract_rank_two(Eigen::Index n, Scalar* __restrict g, const Scalar* __restrict u0, const Scalar* __restrict u1,
                       const Scalar* __restrict r0, const Scalar* __restrict r1) {
  Eigen::Index l = 0;
  for (; l + 2 <= n; l += 2) {  // two columns per pass: u0, u1 loaded once for both
    Scalar* __restrict first = g + l * n;
    Scalar* __restrict second = first + n;
    const Scalar a0 = r0[l], a1 = r0[l + 1], b0 = r1[l], b1 = r1[l + 1];
    for (Eigen::Index i = 0; i < n; ++i) {
      first[i] -= u0[i] * a0 + u1[i] * b0;
      second[i] -= u0[i] * a1 + u1[i] * b1;
    }
  }
  for (; l < n; ++l) {
    Scalar* __restrict column = g + l * n;
    const Scalar a = r0[l], b = r1[l];
    for (Eigen::Index i = 0; i < n; ++i) column[i] -= u0[i] * a + u1[i] * b;
  }
}

/// The KNV sweeps in real arithmetic, for data with the conjugate structure (real A, B: sigma =
/// identity; a complex modal model: sigma from conjugate_state_pairs) and conjugate-closed
/// poles, each follower's eigenvector x_k = P conj(x_j) (P: the permutation sigma). In the
/// coordinates z = Q^H x (Q unitary: z_i = (x_i + x_i') / sqrt 2, z_i' = i (x_i' - x_i) / sqrt 2
/// for a state pair i < i' = sigma(i)) a pair's eigenvectors are z and conj(z), so
/// X = Q Y M with Y = [..., Re z_j, Im z_j, ...] real and M constant: |det X| is |det Y| times a
/// constant, row j of X^{-1} is (r_j - i r_k) Q^H / 2 (r: the rows of Y^{-1}), and one step
/// replaces both columns of a pair by a real rank-two (Woodbury) update of Y^{-1}: the same
/// iterates as the complex rank-one updates of the two columns in turn, with a quarter of their
/// arithmetic. `coefficient` holds the leaders' starting coefficients on entry and every pole's
/// on return (followers: the conjugate); `kappa` receives |x_j| |g_j|. Returns false when the
/// starting eigenvectors are dependent.
template <class Scalar>
bool knv_conjugate_sweeps(const std::vector<EigenvectorSpace<Scalar>>& space, const std::vector<int>& partner,
                          const std::vector<int>& sigma, const PolePlacementOptions<Scalar>& options,
                          std::vector<PlacementVector<Scalar>>& coefficient, int& iterations, std::vector<Scalar>& kappa) {
  using std::abs;
  using std::log;
  using std::sqrt;
  using C = Complex<Scalar>;
  using M = PlacementMatrix<Scalar>;
  using V = PlacementVector<Scalar>;
  using RM = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using RV = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  const int n = static_cast<int>(partner.size());
  const Scalar half_root = sqrt(Scalar(0.5));
  // Q^H applied to the rows of an x-space matrix
  const auto to_z = [&](const M& xs) {
    M z = xs;
    for (int i = 0; i < n; ++i) {
      const int k = sigma[static_cast<std::size_t>(i)];
      if (k <= i) continue;
      z.row(i) = (xs.row(i) + xs.row(k)) * half_root;
      z.row(k) = (xs.row(k) - xs.row(i)) * C(0, half_root);
    }
    return z;
  };
  std::vector<M> basis(static_cast<std::size_t>(n));  // Q^H basis_j, leaders only
  RM y(n, n);
  for (int j = 0; j < n; ++j) {
    const int k = partner[static_cast<std::size_t>(j)];
    if (k < j) continue;
    basis[static_cast<std::size_t>(j)] = to_z(space[static_cast<std::size_t>(j)].basis);
    const V z = basis[static_cast<std::size_t>(j)] * coefficient[static_cast<std::size_t>(j)];
    y.col(j) = z.real();
    if (k != j) y.col(k) = z.imag();
  }
  Eigen::PartialPivLU<RM> lu(y);
  if (!(lu.rcond() > NumericTraits<Scalar>::epsilon())) return false;
  RM g = lu.inverse();  // rows r_j: r_j y_k = delta_jk
  RV du(n), dv(n), gu(n), gv(n), r0(n), r1(n);
  V w(n), c, z(n);
  for (int sweep = 1; sweep <= options.max_sweeps; ++sweep) {
    iterations = sweep;
    Scalar change = 0;  // log |det X| gained this sweep
    for (int j = 0; j < n; ++j) {
      const int k = partner[static_cast<std::size_t>(j)];
      if (k < j) continue;
      const M& sj = basis[static_cast<std::size_t>(j)];
      // the conjugate of X^{-1}'s row j, up to the factor 1/2: r_j + i r_k (a real pole: r_j)
      if (k != j)
        for (int i = 0; i < n; ++i) w(i) = C(g(j, i), g(k, i));
      else
        for (int i = 0; i < n; ++i) w(i) = C(g(j, i), 0);
      c.noalias() = sj.adjoint().lazyProduct(w);  // projection of the normal of the others
      const Scalar size = c.norm();
      if (!(size > Scalar(0)) || !detail::is_finite(size)) continue;
      c /= size;
      z.noalias() = sj.lazyProduct(c);
      // the new columns: Re z (and Im z for a pair); Delta = [du, dv] their change
      du = z.real() - y.col(j);
      if (k == j)
        dv.setZero();
      else
        dv = z.imag() - y.col(k);
      times_two_vectors<Scalar>(n, g.data(), du.data(), dv.data(), gu.data(), gv.data());
      Scalar det;
      if (k == j) {
        det = Scalar(1) + gu(j);
        if (!(abs(det) > Tolerances<Scalar>::update_breakdown())) continue;
        r0 = g.row(j).transpose() / det;
        r1.setZero();
      } else {
        // det X'/det X = det(I + E^T Y^{-1} Delta), E = [e_j, e_k]
        const Scalar c00 = Scalar(1) + gu(j), c01 = gv(j), c10 = gu(k), c11 = Scalar(1) + gv(k);
        det = c00 * c11 - c01 * c10;
        if (!(abs(det) > Tolerances<Scalar>::update_breakdown())) continue;
        // Y'^{-1} = Y^{-1} - (Y^{-1} Delta) (I + E^T Y^{-1} Delta)^{-1} E^T Y^{-1}
        r0 = (c11 * g.row(j) - c01 * g.row(k)).transpose() / det;
        r1 = (c00 * g.row(k) - c10 * g.row(j)).transpose() / det;
      }
      subtract_rank_two<Scalar>(n, g.data(), gu.data(), gv.data(), r0.data(), r1.data());
      y.col(j) = z.real();
      if (k != j) y.col(k) = z.imag();
      change += log(abs(det));
      coefficient[static_cast<std::size_t>(j)] = c;
    }
    if (abs(change) <= options.sweep_tolerance) break;
  }
  kappa.assign(static_cast<std::size_t>(n), Scalar(0));
  for (int j = 0; j < n; ++j) {
    const int k = partner[static_cast<std::size_t>(j)];
    if (k < j) continue;
    if (k == j) {
      kappa[static_cast<std::size_t>(j)] = y.col(j).norm() * g.row(j).norm();
    } else {
      // |x_j| = |z_j| = |(Re z, Im z)|, |g_j| = |r_j - i r_k| / 2
      const Scalar x_size = sqrt(y.col(j).squaredNorm() + y.col(k).squaredNorm());
      const Scalar g_size = sqrt(g.row(j).squaredNorm() + g.row(k).squaredNorm()) / Scalar(2);
      kappa[static_cast<std::size_t>(j)] = kappa[static_cast<std::size_t>(k)] = x_size * g_size;
      coefficient[static_cast<std::size_t>(k)] = coefficient[static_cast<std::size_t>(j)].conjugate();
    }
  }
  return true;
}

}  // namespace detail

/// Robust pole placement for several inputs: Kautsky, Nichols & Van Dooren (1985), method 0.
/// Each closed-loop eigenvector x_j must lie in S_j = {x : (A - p_j I) x in range(B)}, here
/// range((H - p_j I)^{-1} B~) in Hessenberg coordinates (a diagonal A is used as it is), O(n^2 m)
/// per pole. A sweep replaces each x_j by the unit vector of S_j closest to the normal of the
/// other eigenvectors, which is the j-th row of X^{-1}; X^{-1} is kept up to date by a
/// Sherman-Morrison rank-one update per replacement (O(n^2), no QR per column), and |det X|
/// (KNV's measure, maximised by each step) by the same update's scalar. Then K X = [c_1 ...],
/// c_j = K x_j read off S_j's basis, is one linear solve. B square: `detail::place_square`.
/// If A, B are real (or A is a diagonal modal model whose conjugate modes have conjugate rows of
/// B) and the poles are closed under conjugation, conjugate poles get conjugate eigenvectors, so
/// K is real (in the modal case: real in real coordinates, column sigma(i) = conj column i); from
/// 8 states on the sweeps then run in real arithmetic, a rank-two update per conjugate pair
/// (`detail::knv_conjugate_sweeps`).
///
/// \brief The state feedback u = -K x that puts the eigenvalues of A - B K at `poles`.
/// \param a the n x n system matrix A (1/time)
/// \param b the n x m input matrix B, m >= 1 (state units per input unit and time); one input
///   goes to place_poles_single_input, m = n to the square solve; dependent columns (rank
///   r < m, any m) are placed through their r independent combinations, K = V_r K_r
/// \param poles the n requested closed-loop poles (1/time); closed under conjugation for a real K
/// \param options tolerances: pole_tolerance (the accuracy goal of `converged`), sweeps, warnings
/// \return K (m x n, input units per state unit) with the achieved poles, their worst relative
///   error, the closed-loop condition number and a Status: converged only when every achieved pole
///   is within pole_tolerance of its request; a placement that misses is reported, not thrown
/// \throws invalid_argument if the shapes disagree or A, B or the poles are not finite
/// \code
/// Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2, 2), b(2, 1);
/// a(0, 1) = 1.0;                     // a double integrator, x = [theta, theta_dot]
/// b << 0.0, 1.0;
/// const auto placed = place_poles<double>(a, b, {complex(-1, 1), complex(-1, -1)});
/// if (placed.status == Status::converged) std::cout << placed.K << "\n";  // [2 2]
/// \endcode
template <class Scalar>
PolePlacement<Scalar> place_poles(const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& a,
                                  const Eigen::Matrix<Complex<Scalar>, Eigen::Dynamic, Eigen::Dynamic>& b,
                                  const std::vector<Complex<Scalar>>& poles,
                                  const PolePlacementOptions<Scalar>& options = {}) {
  using std::abs;
  using std::log;
  using C = Complex<Scalar>;
  using M = Eigen::Matrix<C, Eigen::Dynamic, Eigen::Dynamic>;
  using V = Eigen::Matrix<C, Eigen::Dynamic, 1>;
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(b.cols());
  FLEXARM_CHECK(a.cols() == n && b.rows() == n, "A, B", "A must be n x n and B n x m");
  FLEXARM_CHECK(m >= 1, "B", "needs at least one column");
  FLEXARM_CHECK(static_cast<int>(poles.size()) == n, "poles", "need " << n << " poles, got " << poles.size());
  FLEXARM_CHECK(detail::all_finite<Scalar>(a) && b.allFinite(), "A, B", "must be finite");
  for (const auto& p : poles) FLEXARM_CHECK(detail::is_finite(std::abs(p)), "poles", "must be finite");
  // Dependent inputs (B of rank r < m, e.g. two sensors that read the same combination of
  // modes, in an observer's dual problem): place with the r independent combinations B V_r and
  // spread the gains back, K = V_r K_r. Then B K = (B V_r) K_r exactly, so the closed loop and
  // its achieved poles are those of the placement, and K has no part in B's null space (the
  // smallest gains that do it).
  if (m > 1)
    if (const auto v = detail::independent_inputs<Scalar>(b)) {
      PolePlacement<Scalar> out = place_poles<Scalar>(a, M(b * *v), poles, options);
      if (out.K.rows() == v->cols()) out.K = *v * out.K;
      const auto r = v->cols();
      out.method += " on " + std::to_string(r) + " independent combination" + (r == 1 ? "" : "s") + " of the " +
                    std::to_string(m) + " inputs (B has rank " + std::to_string(r) + ")";
      return out;
    }
  if (m > n) {  // more columns than states are always dependent: only a zero B is left here
    PolePlacement<Scalar> out;
    out.warning = "B is zero: no input reaches the states";
    return out;
  }
  if (m == 1) return place_poles_single_input<Scalar>(a, b.col(0), poles, options);
  if (m == n) return detail::place_square<Scalar>(a, b, poles, options);

  PolePlacement<Scalar> out;
  out.method = "KNV";
  const bool real_data = detail::is_real_matrix(a) && detail::is_real_matrix(b);
  const bool diagonal = detail::is_diagonal_matrix<Scalar>(a);
  M h, q;
  if (diagonal) {
    h = a;
  } else {
    detail::hessenberg_form<Scalar>(a, b, false, real_data, h, q);
  }
  const M bt = diagonal ? b : M(q.adjoint() * b);
  {
    Eigen::JacobiSVD<M> svd(bt);
    const auto& sv = svd.singularValues();
    if (!(sv(m - 1) > Scalar(n) * NumericTraits<Scalar>::epsilon() * sv(0))) {
      out.warning = "B does not have full column rank";
      return out;
    }
  }
  if (diagonal)
    for (int i = 0; i < n; ++i)
      if (b.row(i).squaredNorm() == Scalar(0)) {
        std::ostringstream s;
        s << "mode " << i << " (eigenvalue " << a(i, i) << ") is not controllable (row " << i
          << " of B is 0): its eigenvalue condition number is infinite and the poles cannot be placed";
        out.warning = s.str();
        return out;
      }
  const Scalar scale = detail::pole_error_scale(poles, options);
  // the conjugate structure (real data, or a modal model of real dynamics with conjugate-closed
  // poles from 8 states on): followers, and the sweeps in real arithmetic
  std::vector<int> sigma;
  std::vector<int> partner = real_data ? detail::conjugate_partners(poles) : std::vector<int>(static_cast<std::size_t>(n), -1);
  if (real_data) {
    sigma.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) sigma[static_cast<std::size_t>(i)] = i;
  } else if (diagonal && n >= 8) {
    sigma = detail::conjugate_state_pairs<Scalar>(a, b);
    if (!sigma.empty()) {
      partner = detail::conjugate_partners(poles);
      if (!detail::conjugate_closed<Scalar>(partner)) {
        sigma.clear();
        partner.assign(static_cast<std::size_t>(n), -1);
      }
    }
  }
  const bool real_sweeps = n >= 8 && !sigma.empty() && detail::conjugate_closed<Scalar>(partner);
  // follower: a pole whose eigenvector is the conjugate of its partner's
  auto follower = [&](int j) {
    const int k = partner[static_cast<std::size_t>(j)];
    return k >= 0 && k < j;
  };
  const Scalar floor = Scalar(n) * NumericTraits<Scalar>::epsilon() * std::max(h.norm(), std::numeric_limits<Scalar>::min());
  std::vector<detail::EigenvectorSpace<Scalar>> space(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    auto& sj = space[static_cast<std::size_t>(j)];
    if (follower(j)) {
      const auto& lead = space[static_cast<std::size_t>(partner[static_cast<std::size_t>(j)])];
      if (real_data) {
        sj.basis = lead.basis.conjugate();
      } else {  // P conj(basis): row i from row sigma(i)
        sj.basis.resize(lead.basis.rows(), lead.basis.cols());
        for (int i = 0; i < n; ++i) sj.basis.row(i) = lead.basis.row(sigma[static_cast<std::size_t>(i)]).conjugate();
      }
      sj.input = lead.input.conjugate();
    } else {
      sj = detail::eigenvector_space<Scalar>(h, bt, poles[static_cast<std::size_t>(j)], diagonal, floor);
    }
  }
  // starting eigenvectors: for a diagonal A the projection of the unit vector of the nearest
  // open-loop mode (X starts near I when the poles move little), else a basis vector
  std::vector<int> mode_of_pole;
  if (diagonal) {
    std::vector<C> lv(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) lv[static_cast<std::size_t>(i)] = a(i, i);
    mode_of_pole = detail::pair_nearest(poles, lv);
  }
  M x(n, n);
  std::vector<V> coefficient(static_cast<std::size_t>(n));  // x_j = basis_j * coefficient_j
  // generic: coefficients of no special structure (fixed phases and sizes), the second try when
  // the first start is dependent. A basis vector per pole can be: with real data and a complex
  // pair, x_j and its conjugate are parallel when that basis vector is real up to a phase.
  const auto start = [&](bool generic) {
    for (int j = 0; j < n; ++j) {
      if (follower(j)) continue;
      const M& s = space[static_cast<std::size_t>(j)].basis;
      V c = V::Zero(s.cols());
      if (generic) {
        for (Eigen::Index k = 0; k < c.size(); ++k)
          c(k) = std::polar(Scalar(1) + Scalar(k) / Scalar(4), Scalar(0.9) + Scalar(1.7) * Scalar(j) + Scalar(2.3) * Scalar(k));
      } else {
        if (diagonal) c = s.row(mode_of_pole[static_cast<std::size_t>(j)]).adjoint();
        if (!(c.norm() > detail::Tolerances<Scalar>::coefficient_floor())) {
          c.setZero();
          c(j % s.cols()) = 1;
        }
      }
      c /= c.norm();
      coefficient[static_cast<std::size_t>(j)] = c;
      x.col(j) = s * c;
      const int k = partner[static_cast<std::size_t>(j)];
      if (k > j) {
        coefficient[static_cast<std::size_t>(k)] = c.conjugate();
        x.col(k) = x.col(j).conjugate();
      }
    }
  };
  start(false);
  std::vector<Scalar> kappa;
  const char* const dependent_start = "no independent set of closed-loop eigenvectors to start from: the poles cannot be "
                                      "placed (uncontrollable model, or a pole repeated more often than there are inputs)";
  if (real_sweeps) {
    const int iterations_before = out.iterations;
    bool swept = detail::knv_conjugate_sweeps<Scalar>(space, partner, sigma, options, coefficient, out.iterations, kappa);
    if (!swept) {
      start(true);
      out.iterations = iterations_before;
      kappa.clear();
      swept = detail::knv_conjugate_sweeps<Scalar>(space, partner, sigma, options, coefficient, out.iterations, kappa);
    }
    if (!swept) {
      out.warning = dependent_start;
      return out;
    }
    for (int j = 0; j < n; ++j) x.col(j) = space[static_cast<std::size_t>(j)].basis * coefficient[static_cast<std::size_t>(j)];
  } else {
    Eigen::PartialPivLU<M> lu(x);
    if (!(lu.rcond() > NumericTraits<Scalar>::epsilon())) {
      start(true);
      lu.compute(x);
    }
    if (!(lu.rcond() > NumericTraits<Scalar>::epsilon())) {
      out.warning = dependent_start;
      return out;
    }
    M g = lu.inverse();  // rows g_j: g_j x_k = delta_jk
    // replace column j of X by xj, updating G = X^{-1}; returns log|det X'/det X| (or NaN: skipped)
    auto replace = [&](int j, const V& xj) -> Scalar {
      const V delta = xj - x.col(j);
      const C denominator = C(1) + (g.row(j) * delta).value();
      if (!(abs(denominator) > detail::Tolerances<Scalar>::update_breakdown())) return std::numeric_limits<Scalar>::quiet_NaN();
      const V gd = g * delta;
      const Eigen::Matrix<C, 1, Eigen::Dynamic> gj = g.row(j) / denominator;
      g.noalias() -= gd * gj;
      x.col(j) = xj;
      return log(abs(denominator));
    };
    for (int sweep = 1; sweep <= options.max_sweeps; ++sweep) {
      out.iterations = sweep;
      Scalar change = 0;  // log |det X| gained this sweep
      for (int j = 0; j < n; ++j) {
        if (follower(j)) continue;
        const auto& s = space[static_cast<std::size_t>(j)];
        V c = s.basis.adjoint() * g.row(j).adjoint();  // projection of the normal of the others
        const Scalar size = c.norm();
        if (!(size > Scalar(0)) || !detail::is_finite(size)) continue;
        c /= size;
        const V xj = s.basis * c;
        const V previous = x.col(j);
        const Scalar gained = replace(j, xj);
        if (std::isnan(static_cast<double>(gained))) continue;
        const int k = partner[static_cast<std::size_t>(j)];
        if (k > j) {
          const Scalar also = replace(k, xj.conjugate());
          if (std::isnan(static_cast<double>(also))) {
            replace(j, previous);  // keep the pair conjugate: undo the step
            continue;
          }
          coefficient[static_cast<std::size_t>(k)] = c.conjugate();
          change += also;
        }
        coefficient[static_cast<std::size_t>(j)] = c;
        change += gained;
      }
      if (abs(change) <= options.sweep_tolerance) break;
    }
    // kappa_j = |x_j| |g_j| from G = X^{-1} as updated (rounding in G changes kappa, a
    // sensitivity, only in its last digits)
    for (int j = 0; j < n; ++j) kappa.push_back(x.col(j).norm() * g.row(j).norm());
  }
  // K~ X = [W_1 a_1, ..., W_n a_n], from a fresh factorisation of X
  M w(m, n);
  for (int j = 0; j < n; ++j)
    w.col(j) = space[static_cast<std::size_t>(j)].input * coefficient[static_cast<std::size_t>(j)];
  Eigen::PartialPivLU<M> xlu(x.transpose());
  const M kt = xlu.solve(w.transpose()).transpose();
  out.K = diagonal ? kt : M(kt * q.adjoint());
  if (!out.K.allFinite()) {
    out.warning = "no independent set of closed-loop eigenvectors: the poles cannot be placed (uncontrollable model, "
                  "or a pole repeated more often than there are inputs)";
    return out;
  }
  if (real_data && detail::conjugate_closed<Scalar>(partner)) out.K = out.K.real().template cast<C>();
  if (diagonal && detail::achieved_for_diagonal<Scalar>(out, a.diagonal(), b, poles, mode_of_pole, scale, kappa)) {
    const std::string before = out.warning;
    // lazyProduct: B K (n x m times m x n) without the general product's packing
    detail::judge_placement<Scalar>(out, poles, kappa, M(a - b.lazyProduct(out.K)).norm(), true, options, scale);
    if (out.status == Status::converged) return out;
    out.warning = before;  // not confirmed by the certificate: the eigen-solve decides
  }
  detail::achieved_by_eigen_solve<Scalar>(out, a, b, poles, scale);
  detail::judge_placement<Scalar>(out, poles, kappa, Scalar(0), false, options, scale);
  return out;
}

}  // namespace flexarm
