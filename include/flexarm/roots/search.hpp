// SPDX-License-Identifier: MIT
/// \file
/// \brief The first N eigenvalues of a chain: seeded Muller with deflation, certified by a count.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/roots/argument_principle.hpp"
#include "flexarm/roots/muller.hpp"
#include "flexarm/roots/root_order.hpp"

namespace flexarm {

template <class Scalar>
struct Root {
  Complex<Scalar> value;
  /// Dimensionless residual of the characteristic function at the root (CharacteristicValue::relative).
  Scalar residual = 0;
  int iterations = 0;
};

template <class Scalar>
struct RootSet {
  std::vector<Root<Scalar>> roots;  ///< ordered by |s|, then by imaginary part (conjugates adjacent)
  Status status = Status::failed;
  /// Roots found and roots counted (argument principle) in |s| < radius; certified when equal.
  int found_in_disc = 0;
  int counted_in_disc = -1;
  Scalar radius = 0;
  bool certified = false;
  int evaluations = 0;
  std::string message;
};

template <class Scalar>
struct RootSearchOptions {
  int count = 10;  ///< N: the roots of smallest magnitude; a conjugate pair cut by N is completed
  MullerOptions<Scalar> muller{};
  int max_rounds = 6;  ///< rounds of seeding (each round widens or densifies the seeds)
  /// Roots within this relative distance are one root (two Muller runs that met the same root).
  Scalar duplicate_tolerance = Scalar(1e-9);
  /// A root whose imaginary part is below this times |s| is taken as real (the characteristic
  /// function of a real chain is real on the real axis, so such a root is real to rounding).
  Scalar real_tolerance = Scalar(1e-10);
};

namespace detail {

/// Bounds that keep the search's integer seed and sample counts in range on extreme chains.
/// 2000 eigenvalues of beams need ~23 000 seeds (6 rounds) and ~8 pi 2000 = 50 000 arc samples.
constexpr int kMaxImaginarySeeds = 1 << 20;
constexpr int kMaxArcSamples = 1 << 16;

/// Sum over beams of L (mu/EI)^(1/4): beta_total = G sqrt(omega) on the imaginary axis, and beam
/// eigenvalues come about once per pi of beta_total, so omega(phi) = (pi phi / G)^2 spaces seeds
/// by mode count phi.
template <class Scalar>
Scalar beta_growth(const BasicChain<Scalar>& chain) {
  using std::pow;
  Scalar g = 0;
  for (const auto& e : chain.elements())
    if (const auto* b = std::get_if<BasicBeam<Scalar>>(&e)) g += b->length * pow(b->mu / b->EI, Scalar(0.25));
  return g;
}

/// The found roots (upper members) with their conjugates and the zero root's multiplicity, in
/// the order of RootOrder.
template <class Scalar>
std::vector<Complex<Scalar>> with_conjugates(const std::vector<Complex<Scalar>>& upper, int zero_multiplicity) {
  std::vector<Complex<Scalar>> all(static_cast<std::size_t>(zero_multiplicity), Complex<Scalar>(0));
  for (const auto& r : upper) {
    all.push_back(r);
    if (r.imag() != Scalar(0)) all.push_back(std::conj(r));
  }
  sort_roots(all);
  return all;
}

}  // namespace detail

/// The first N eigenvalues (roots of det P_h(s), eq. 8) of a chain by magnitude.
///
/// Method: Muller runs seeded along the imaginary axis (where lightly damped modes lie), along the
/// real axis (overdamped and unstable real roots) and, if the count demands, on a polar grid of
/// the upper half plane; each run deflates the nearby roots already found so that it cannot return
/// to them. Roots of real chains come in conjugate pairs, so only Im s >= 0 is searched. Roots at
/// s = 0 are counted by the argument principle in a tiny disc and divided out exactly. The result
/// is certified when the argument principle counts as many roots in |s| < R as were found, with R
/// between the N-th root and the next.
///
/// find_eigenvalues_of runs the same search on another formulation of the characteristic
/// function f: Complex -> ScaledComplex (the benchmark uses it for the plain product); the
/// chain supplies the frequency scale of the seeds and the reported residuals.
template <class Scalar, class F>
RootSet<Scalar> find_eigenvalues_of(const BasicChain<Scalar>& chain, F&& characteristic_function,
                                    const RootSearchOptions<Scalar>& options = {}) {
  using std::abs;
  using std::log;
  using std::pow;
  using C = Complex<Scalar>;
  FLEXARM_CHECK(options.count >= 1, "count", "must be at least 1");
  const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
  RootSet<Scalar> out;
  auto raw = [&](const C& s) {
    ++out.evaluations;
    return characteristic_function(s);
  };

  const Scalar g = detail::beta_growth(chain);
  // omega at mode count phi; chains without beams get a unit scale and log-spaced seeds
  auto omega_at = [&](Scalar phi) { return g > 0 ? pow(pi * phi / g, Scalar(2)) : pow(Scalar(10), phi - Scalar(3)); };
  const Scalar omega1 = omega_at(Scalar(0.5));
  // seeds are spaced from omega1 (zero or inf would never end the real-axis sweep); validated
  // beams keep it inside the range (BasicBeam::max_frequency_decades)
  FLEXARM_CHECK(detail::is_finite(omega1) && omega1 > 0, "chain",
                "the frequency scale of the chain's beams (" << omega1 << " rad/s) is out of range");

  // roots at the origin: exact zero of D(0), multiplicity from a count in a tiny disc
  int zero_multiplicity = 0;
  {
    const auto d0 = characteristic(chain, C(0));
    if (d0.value.mantissa == C(0) || d0.relative < Scalar(64) * NumericTraits<Scalar>::epsilon() ||
        characteristic_function(C(0)).mantissa == C(0)) {
      const auto c = count_roots_in_disc<Scalar>(raw, C(0), omega1 * Scalar(1e-7), true);
      zero_multiplicity = c.reliable ? c.count : 0;
    }
  }
  std::vector<C> found;  // upper half plane and real axis, excluding the origin
  // f(s) / (s^z prod over `nearby` of (s - r)(s - conj r)): the found roots divided out. The
  // factors are multiplied (a conjugate pair is one product, (s - Re r)^2 + (Im r)^2) and divided
  // once; the product is rescaled by a power of two whenever it leaves [2^-300, 2^300], so it can
  // neither overflow nor underflow, and the scale goes into the log scale.
  auto deflated = [&](const C& s, const std::vector<C>& nearby) {
    ScaledComplex<Scalar> v = raw(s);
    C product(1);
    int exponent = 0;  // product x 2^exponent is the true product
    auto multiply = [&](const C& d) {
      product *= d;
      const Scalar size = std::max(abs(product.real()), abs(product.imag()));
      if (size > Scalar(0x1p300) || (size < Scalar(0x1p-300) && size > Scalar(0))) {
        int e = 0;
        std::frexp(static_cast<double>(size), &e);
        product = C(std::ldexp(product.real(), -e), std::ldexp(product.imag(), -e));
        exponent += e;
      }
    };
    for (int k = 0; k < zero_multiplicity; ++k) multiply(s);
    for (const C& r : nearby) {
      if (r.imag() == Scalar(0)) {
        multiply(s - r);
      } else {
        const C d = s - r.real();
        multiply(d * d + r.imag() * r.imag());
      }
    }
    v.mantissa /= product;
    v.log_scale -= Scalar(exponent) * Scalar(0.69314718055994530941723212145817657L);
    return v;
  };
  auto is_new = [&](const C& r) {
    for (const C& q : found)
      if (abs(r - q) <= options.duplicate_tolerance * std::max(abs(r), omega1 * Scalar(1e-12))) return false;
    return true;
  };
  // One Muller run from `seed`, deflated by the roots found so far within its range (so it cannot
  // return to one) and confined to |s - seed| <= reach: each seed covers its own neighbourhood, and a run that
  // wanders off to another seed's roots stops at once instead of converging far away.
  std::vector<C> nearby;
  auto run_from = [&](const C& seed, const C& direction, Scalar h, Scalar reach) {
    // roots beyond twice the reach cannot be reached and barely shape f near the seed
    nearby.clear();
    for (const C& r : found)
      if (abs(r - seed) <= Scalar(2) * reach || abs(std::conj(r) - seed) <= Scalar(2) * reach) nearby.push_back(r);
    auto f = [&](const C& s) { return deflated(s, nearby); };
    MullerOptions<Scalar> muller_options = options.muller;
    if (muller_options.max_distance == Scalar(0)) muller_options.max_distance = reach;
    auto r = muller<Scalar>(f, seed - h * direction, seed + h * direction, seed, muller_options);
    if (r.status != Status::converged) return;
    C root = r.root;
    // a genuine root: |f| there is far below |f| a little way off (rules out Muller stopping on
    // rounding noise where f is flat, e.g. seeds very close to a non-root origin)
    {
      const Scalar probe = Scalar(1e-4) * std::max(abs(root), omega1 * Scalar(1e-9));
      const auto v0 = f(root), vp = f(root + probe), vm = f(root - probe);
      auto rel = [&](const ScaledComplex<Scalar>& v) { return abs(v.mantissa) * std::exp(v.log_scale - vp.log_scale); };
      if (!(rel(v0) <= Scalar(1e-5) * std::max(rel(vp), rel(vm)))) return;
    }
    if (root.imag() < 0) root = std::conj(root);
    if (abs(root.imag()) <= options.real_tolerance * abs(root)) root = C(root.real(), 0);
    if (abs(root) <= omega1 * Scalar(1e-12) && zero_multiplicity > 0) return;
    if (is_new(root)) found.push_back(root);
  };

  Scalar phi_max = Scalar(options.count) / 2 + Scalar(3);
  int seeded_to = 0;  // seeds j/2 for j <= seeded_to have been run
  bool grid_done = false;
  for (int round = 0; round < options.max_rounds; ++round) {
    // every round runs all seeds up to j_max: past kMaxImaginarySeeds (many rounds on a large
    // count) the search would not finish in reasonable time, and j_max must stay an int
    if (!(2 * phi_max <= Scalar(detail::kMaxImaginarySeeds))) break;
    const int j_max = static_cast<int>(std::ceil(static_cast<double>(2 * phi_max)));
    if (seeded_to == 0) {
      for (int k = 8; k >= 1; --k) {  // near the origin: soft joints and nearly rigid modes
        const Scalar w = omega1 * pow(Scalar(10), Scalar(-k));
        run_from(C(0, w), C(0, 1), w / 4, Scalar(10) * w);  // reach: up to the next decade's seed
        run_from(C(-w, 0), C(1, 0), w / 4, Scalar(10) * w);
      }
    }
    for (int j = seeded_to + 1; j <= j_max; ++j) {
      const Scalar w = omega_at(Scalar(j) / 2);
      const Scalar spacing = w - omega_at(Scalar(j - 1) / 2);
      // reach: damped roots of about this |s| too, but at most a few seeds' spacings
      run_from(C(0, w), C(0, 1), spacing / 4, std::min(w, Scalar(8) * spacing));
    }
    // real roots (overdamped or unstable) are few: log-spaced seeds, four per decade
    for (Scalar w = std::max(omega1, omega_at(Scalar(seeded_to) / 2)); w <= omega_at(Scalar(j_max) / 2);
         w *= Scalar(1.7782794100389228)) {
      run_from(C(-w, 0), C(1, 0), w / 8, w);
      run_from(C(w, 0), C(1, 0), w / 8, w);
    }
    seeded_to = std::max(seeded_to, j_max);

    // order: magnitude, then imaginary part
    std::vector<C> all = detail::with_conjugates(found, zero_multiplicity);
    if (static_cast<int>(all.size()) <= options.count && g == Scalar(0) && !all.empty()) {
      // a chain without beams has finitely many roots: certify all of them at once with a
      // contour well beyond the largest
      const Scalar radius = Scalar(4) * abs(all.back());
      RootCountOptions<Scalar> count_options;
      count_options.initial_samples = 64 + 16 * static_cast<int>(all.size());
      const auto counted = count_roots_in_disc<Scalar>(raw, C(0), radius, true, count_options);
      if (counted.reliable && counted.count == static_cast<int>(all.size())) {
        out.radius = radius;
        out.found_in_disc = out.counted_in_disc = counted.count;
        out.certified = true;
        out.status = Status::converged;
        for (const C& r : all) out.roots.push_back({r, characteristic(chain, r).relative, 0});
        out.message = "certified: the chain has " + std::to_string(all.size()) +
                      " eigenvalues in all (no beams), found and counted in |s| < " + std::to_string(static_cast<double>(radius));
        return out;
      }
    }
    if (static_cast<int>(all.size()) <= options.count) {
      phi_max *= Scalar(1.5);
      continue;
    }
    // complete a conjugate pair cut by N, then put the contour halfway to the next magnitude
    std::size_t n = static_cast<std::size_t>(options.count);
    const Scalar tie = Scalar(1e-9);
    while (n < all.size() && abs(abs(all[n]) - abs(all[n - 1])) <= tie * abs(all[n])) ++n;
    if (n >= all.size()) {
      phi_max *= Scalar(1.5);
      continue;
    }
    const Scalar radius = (abs(all[n - 1]) + abs(all[n])) / 2;
    RootCountOptions<Scalar> count_options;
    // the phase winds once per root inside and about once per pi of beta_total along the arc
    // the arc term is capped before the cast: a radius set by a huge non-beam root (a stiff spring
    // on a tiny mass) would overflow the int; bisection still refines wherever the phase jumps
    const double arc_samples = 4 * static_cast<double>(g) * std::sqrt(static_cast<double>(radius));
    count_options.initial_samples =
        32 + 4 * static_cast<int>(n) + (arc_samples < detail::kMaxArcSamples ? static_cast<int>(arc_samples) : detail::kMaxArcSamples);
    const auto counted = count_roots_in_disc<Scalar>(raw, C(0), radius, true, count_options);
    out.radius = radius;
    out.found_in_disc = static_cast<int>(n);
    out.counted_in_disc = counted.reliable ? counted.count : -1;
    if (counted.reliable && counted.count == static_cast<int>(n)) {
      out.certified = true;
      out.status = Status::converged;
      out.roots.clear();
      for (std::size_t k = 0; k < n; ++k) {
        const auto cv = characteristic(chain, all[k]);
        out.roots.push_back({all[k], cv.relative, 0});
      }
      out.message = "certified: " + std::to_string(n) + " roots found and counted in |s| < " + std::to_string(static_cast<double>(radius));
      return out;
    }
    // missed roots (or an unresolved contour): densify with a polar grid of the half disc
    if (!grid_done) {
      for (int j = 1; j <= seeded_to; ++j) {
        const Scalar w = omega_at(Scalar(j) / 2);
        const Scalar spacing = w - omega_at(Scalar(j - 1) / 2);
        for (int a = 1; a <= 7; ++a) {
          const Scalar angle = pi * Scalar(a) / Scalar(8);
          run_from(w * C(std::cos(angle), std::sin(angle)), C(0, 1), spacing / 4, w / 2);
        }
      }
      grid_done = true;
    } else {
      phi_max *= Scalar(1.25);
    }
  }
  // not certified: report what was found, ordered, with the shortfall
  std::vector<C> all = detail::with_conjugates(found, zero_multiplicity);
  if (static_cast<int>(all.size()) > options.count) all.resize(static_cast<std::size_t>(options.count));
  for (const C& r : all) out.roots.push_back({r, characteristic(chain, r).relative, 0});
  out.status = Status::max_iterations;
  out.message = "not certified after " + std::to_string(options.max_rounds) + " seeding rounds: found " +
                std::to_string(out.found_in_disc) + " roots in |s| < " + std::to_string(static_cast<double>(out.radius)) +
                ", the argument principle counts " + std::to_string(out.counted_in_disc);
  return out;
}

template <class Scalar>
RootSet<Scalar> find_eigenvalues(const BasicChain<Scalar>& chain, const RootSearchOptions<Scalar>& options = {}) {
  return find_eigenvalues_of(
      chain, [&chain](const Complex<Scalar>& s) { return characteristic(chain, s).value; }, options);
}

}  // namespace flexarm
