// SPDX-License-Identifier: MIT
/// \file
/// \brief The first N eigenvalues of a chain: by the Wittrick-Williams count on a conservative
/// chain, else seeded Muller with deflation certified by the argument principle.
///
/// find_eigenvalues takes the count where the physics allows it (RootSearchOptions::certificate,
/// docs/wittrick_williams.md): roots/wittrick_williams.hpp brackets and certifies every root of
/// a chain without dampers or velocity feedback from one sweep per count. Otherwise the search
/// is a short driver (EigenvalueSearch::run) over named steps, as Spectra's
/// compute() is: roots at the origin are counted and divided out (deflation), Muller runs are
/// seeded along the axes and, if the count demands, on a polar grid (seeding), and the roots
/// found are certified by an argument-principle count between the N-th root and the next
/// (certification). Every threshold is named in detail/tolerances.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "flexarm/chain/characteristic.hpp"
#include "flexarm/detail/tolerances.hpp"
#include "flexarm/roots/argument_principle.hpp"
#include "flexarm/roots/muller.hpp"
#include "flexarm/roots/root_order.hpp"
#include "flexarm/roots/root_set.hpp"
#include "flexarm/roots/wittrick_williams.hpp"

namespace flexarm {

namespace detail {

/// Bounds that keep the search's integer seed and sample counts in range on extreme chains.
/// 2000 eigenvalues of beams need ~23 000 seeds (6 rounds) and ~8 pi 2000 = 50 000 arc samples.
constexpr int kMaxImaginarySeeds = 1 << 20;
constexpr int kMaxArcSamples = 1 << 16;

/// The found roots (upper members) with their conjugates and the zero root's multiplicity, in
/// the order of RootOrder; each carries the iterations of the run that found it.
template <class Scalar>
std::vector<Root<Scalar>> with_conjugates(const std::vector<Root<Scalar>>& upper, int zero_multiplicity) {
  std::vector<Root<Scalar>> all(static_cast<std::size_t>(zero_multiplicity), Root<Scalar>{Complex<Scalar>(0), 0, 0});
  for (const auto& r : upper) {
    all.push_back(r);
    if (r.value.imag() != Scalar(0)) all.push_back({std::conj(r.value), 0, r.iterations});
  }
  std::sort(all.begin(), all.end(),
            [](const Root<Scalar>& a, const Root<Scalar>& b) { return RootOrder<Scalar>::before(a.value, b.value); });
  return all;
}

/// f(s) / (s^z prod over `nearby` of (s - r)(s - conj r)): the found roots divided out of the
/// characteristic function. The factors are multiplied (a conjugate pair is one product,
/// (s - Re r)^2 + (Im r)^2) and divided once; the product is rescaled by a power of two whenever
/// it leaves [2^-e, 2^e] (Tolerances::rescale_exponent), so it can neither overflow nor
/// underflow, and the scale goes into the log scale.
template <class Scalar>
ScaledComplex<Scalar> deflate(ScaledComplex<Scalar> v, const Complex<Scalar>& s, int zero_multiplicity,
                              const std::vector<Root<Scalar>>& nearby) {
  using std::abs;
  using std::frexp;
  using std::ldexp;
  using C = Complex<Scalar>;
  constexpr int limit = Tolerances<Scalar>::rescale_exponent();
  constexpr Scalar high = power_of_two<Scalar>(limit), low = power_of_two<Scalar>(-limit);
  C product(1);
  int exponent = 0;  // product x 2^exponent is the true product
  auto multiply = [&](const C& d) {
    product *= d;
    const Scalar size = std::max(abs(product.real()), abs(product.imag()));
    if (size > high || (size < low && size > Scalar(0))) {
      int e = 0;
      frexp(size, &e);
      product = C(ldexp(product.real(), -e), ldexp(product.imag(), -e));
      exponent += e;
    }
  };
  for (int k = 0; k < zero_multiplicity; ++k) multiply(s);
  for (const auto& root : nearby) {
    const C r = root.value;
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
}

/// The search's state and its named steps; find_eigenvalues_of runs it.
/// F gives the characteristic function's value, R its dimensionless residual (CharacteristicValue::relative).
template <class Scalar, class F, class R>
class EigenvalueSearch {
 public:
  using C = Complex<Scalar>;
  using Tol = Tolerances<Scalar>;

  EigenvalueSearch(const BasicChain<Scalar>& chain, F& characteristic_function, R& residual,
                   const RootSearchOptions<Scalar>& options)
      : chain_(chain), f_(characteristic_function), residual_(residual), options_(options), g_(beta_growth(chain)) {
    FLEXARM_CHECK(options.count >= 1, "count", "must be at least 1");
    FLEXARM_CHECK(options.certificate != Certificate::wittrick_williams, "certificate",
                  "wittrick_williams applies to find_eigenvalues of a conservative chain (its own characteristic), "
                  "not to another characteristic function such as a closed loop's: use automatic or argument_principle");
    omega1_ = omega_at(Scalar(0.5));
    // seeds are spaced from omega1 (zero or inf would never end the real-axis sweep); validated
    // beams keep it inside the range (BasicBeam::max_frequency_decades)
    FLEXARM_CHECK(detail::is_finite(omega1_) && omega1_ > 0, "chain",
                  "the frequency scale of the chain's beams (" << omega1_ << " rad/s) is out of range");
    phi_max_ = Scalar(options.count) / 2 + Scalar(3);
  }

  /// The driver: deflate the origin, then rounds of seeding, each followed by an attempt to
  /// certify; a round that finds too few roots widens the seeds, one that cannot certify
  /// densifies them once (a polar grid) and then widens.
  RootSet<Scalar> run() {
    deflate_origin();
    if (seed_from_neighbours()) return std::move(out_);
    for (int round = 0; round < options_.max_rounds; ++round) {
      if (!seed_round()) break;
      const std::vector<Root<Scalar>> all = with_conjugates(found_, zero_multiplicity_);
      if (certify_finite_spectrum(all)) return std::move(out_);
      if (static_cast<int>(all.size()) <= options_.count) {
        phi_max_ *= Scalar(1.5);
        continue;
      }
      const std::size_t n = first_n_with_pairs(all);
      if (n >= all.size()) {
        phi_max_ *= Scalar(1.5);
        continue;
      }
      if (certify_first(all, n)) return std::move(out_);
      if (beyond_count_limit_) break;  // more seeds cannot bring the disc back inside the limit
      densify();
    }
    return report_uncertified();
  }

 private:
  // --- evaluations -----------------------------------------------------------------------

  ScaledComplex<Scalar> raw(const C& s) {
    ++out_.evaluations;
    return f_(s);
  }
  /// omega at mode count phi; chains without beams get a unit scale and log-spaced seeds
  Scalar omega_at(Scalar phi) const { return mode_count_frequency(g_, phi); }

  // --- deflation ---------------------------------------------------------------------------

  /// Roots at the origin: an exact zero of D(0), multiplicity from a count in a tiny disc.
  void deflate_origin() {
    // an exact zero of the value has residual 0 as well
    if (residual_(C(0)) < Tol::zero_value() || f_(C(0)).mantissa == C(0)) {
      const auto c = count_roots_in_disc<Scalar>([this](const C& s) { return raw(s); }, C(0), omega1_ * Tol::zero_disc(),
                                                 true);
      zero_multiplicity_ = c.status == Status::converged ? c.count : 0;
    }
  }

  /// Whether r is a root not yet found (duplicate_tolerance relative to |r|).
  bool is_new(const C& r) const {
    using std::abs;
    for (const auto& q : found_)
      if (abs(r - q.value) <= options_.duplicate_tolerance * std::max(abs(r), omega1_ * Tol::origin_scale())) return false;
    return true;
  }

  // --- seeding ------------------------------------------------------------------------------

  /// One Muller run from `seed`, deflated by the roots found so far within its range (so it
  /// cannot return to one) and confined to |s - seed| <= reach: each seed covers its own
  /// neighbourhood, and a run that wanders off to another seed's roots stops at once instead
  /// of converging far away. A genuine new root joins found_ (its upper member).
  void run_from(const C& seed, const C& direction, Scalar h, Scalar reach) {
    using std::abs;
    // roots beyond twice the reach cannot be reached and barely shape f near the seed
    nearby_.clear();
    for (const auto& r : found_)
      if (abs(r.value - seed) <= Scalar(2) * reach || abs(std::conj(r.value) - seed) <= Scalar(2) * reach)
        nearby_.push_back(r);
    auto f = [this](const C& s) { return deflate(raw(s), s, zero_multiplicity_, nearby_); };
    MullerOptions<Scalar> muller_options = options_.muller;
    if (muller_options.max_distance == Scalar(0)) muller_options.max_distance = reach;
    const auto r = muller<Scalar>(f, seed - h * direction, seed + h * direction, seed, muller_options);
    if (r.status != Status::converged || !is_genuine_root(f, r.root)) return;
    C root = r.root;
    if (root.imag() < 0) root = std::conj(root);
    if (abs(root.imag()) <= options_.real_tolerance * abs(root)) root = C(root.real(), 0);
    if (abs(root) <= omega1_ * Tol::origin_scale() && zero_multiplicity_ > 0) return;
    if (is_new(root)) found_.push_back({root, 0, r.iterations});
  }

  /// A genuine root: |f| there is far below |f| a little way off (rules out Muller stopping on
  /// rounding noise where f is flat, e.g. seeds very close to a non-root origin).
  template <class G>
  bool is_genuine_root(G& f, const C& root) const {
    using std::abs;
    using std::exp;
    const Scalar probe = Tol::probe_step() * std::max(abs(root), omega1_ * Tol::probe_floor());
    const auto v0 = f(root), vp = f(root + probe), vm = f(root - probe);
    auto rel = [&](const ScaledComplex<Scalar>& v) { return abs(v.mantissa) * exp(v.log_scale - vp.log_scale); };
    return rel(v0) <= Tol::root_contrast() * std::max(rel(vp), rel(vm));
  }

  /// Seeds from a neighbouring chain's roots (RootSearchOptions::seeds), then one attempt to
  /// certify the first `count`: between the count-th root and the next when a run found more,
  /// else on a circle 1/8 beyond the count-th root (a root missed inside that ring makes the
  /// count disagree, and the regular search takes over).
  bool seed_from_neighbours() {
    using std::abs;
    if (options_.seeds.empty()) return false;
    for (const C& seed : options_.seeds) {
      if (seed.imag() < Scalar(0) || seed == C(0)) continue;  // the conjugate's run finds it; zeros are deflated
      const Scalar size = std::max(abs(seed), omega1_ * Tol::origin_scale());
      // a neighbour's root moves a small fraction of its size: start close, reach a quarter
      run_from(seed, seed.imag() > Scalar(0) ? C(0, 1) : C(1, 0), size * Tol::seed_step(), size * Tol::seed_reach());
    }
    const std::vector<Root<Scalar>> all = with_conjugates(found_, zero_multiplicity_);
    if (static_cast<int>(all.size()) < options_.count) return false;
    const std::size_t n = first_n_with_pairs(all);
    if (n == 0 || n > all.size()) return false;
    const Scalar radius = n < all.size() ? (abs(all[n - 1].value) + abs(all[n].value)) / 2
                                         : abs(all[n - 1].value) * Scalar(1.125);
    return certify_first(all, n, radius);
  }

  /// One round of seeds up to mode count phi_max_: near the origin (first round only), along
  /// the imaginary axis, along the real axis. False when the seed count would leave range.
  bool seed_round() {
    using std::ceil;
    // every round runs all seeds up to j_max: past kMaxImaginarySeeds (many rounds on a large
    // count) the search would not finish in reasonable time, and j_max must stay an int
    if (!(2 * phi_max_ <= Scalar(kMaxImaginarySeeds))) return false;
    const int j_max = static_cast<int>(ceil(2 * phi_max_));
    if (seeded_to_ == 0) seed_near_origin();
    seed_imaginary_axis(j_max);
    seed_real_axis(j_max);
    seeded_to_ = std::max(seeded_to_, j_max);
    return true;
  }

  /// Soft joints and nearly rigid modes: eight decades below omega1, on both axes.
  void seed_near_origin() {
    using std::pow;
    for (int k = 8; k >= 1; --k) {
      const Scalar w = omega1_ * pow(Scalar(10), Scalar(-k));
      run_from(C(0, w), C(0, 1), w / 4, Scalar(10) * w);  // reach: up to the next decade's seed
      run_from(C(-w, 0), C(1, 0), w / 4, Scalar(10) * w);
    }
  }

  /// Lightly damped modes: seeds j/2 modes apart on the imaginary axis, past those already run.
  void seed_imaginary_axis(int j_max) {
    for (int j = seeded_to_ + 1; j <= j_max; ++j) {
      const Scalar w = omega_at(Scalar(j) / 2);
      const Scalar spacing = w - omega_at(Scalar(j - 1) / 2);
      // reach: damped roots of about this |s| too, but at most a few seeds' spacings
      run_from(C(0, w), C(0, 1), spacing / 4, std::min(w, Scalar(8) * spacing));
    }
  }

  /// Real roots (overdamped or unstable) are few: log-spaced seeds, four per decade, both signs.
  void seed_real_axis(int j_max) {
    for (Scalar w = std::max(omega1_, omega_at(Scalar(seeded_to_) / 2)); w <= omega_at(Scalar(j_max) / 2);
         w *= Scalar(1.7782794100389228)) {
      run_from(C(-w, 0), C(1, 0), w / 8, w);
      run_from(C(w, 0), C(1, 0), w / 8, w);
    }
  }

  /// Missed roots (or an unresolved contour): a polar grid of the half disc the first time,
  /// wider seeds after that.
  void densify() {
    if (grid_done_) {
      phi_max_ *= Scalar(1.25);
      return;
    }
    const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
    for (int j = 1; j <= seeded_to_; ++j) {
      using std::cos;
      using std::sin;
      const Scalar w = omega_at(Scalar(j) / 2);
      const Scalar spacing = w - omega_at(Scalar(j - 1) / 2);
      for (int a = 1; a <= 7; ++a) {
        const Scalar angle = pi * Scalar(a) / Scalar(8);
        run_from(w * C(cos(angle), sin(angle)), C(0, 1), spacing / 4, w / 2);
      }
    }
    grid_done_ = true;
  }

  // --- certification -------------------------------------------------------------------------

  /// N, raised to complete a conjugate pair cut by N (magnitudes equal to the pair tolerance).
  std::size_t first_n_with_pairs(const std::vector<Root<Scalar>>& all) const {
    using std::abs;
    std::size_t n = static_cast<std::size_t>(options_.count);
    while (n < all.size() && abs(abs(all[n].value) - abs(all[n - 1].value)) <=
                                 RootOrder<Scalar>::conjugate_tolerance() * abs(all[n].value))
      ++n;
    return n;
  }

  /// A chain without beams has finitely many roots: when no more than N were found, certify
  /// all of them at once with a contour well beyond the largest.
  bool certify_finite_spectrum(const std::vector<Root<Scalar>>& all) {
    using std::abs;
    if (!(static_cast<int>(all.size()) <= options_.count && g_ == Scalar(0) && !all.empty())) return false;
    const Scalar radius = Scalar(4) * abs(all.back().value);
    RootCountOptions<Scalar> count_options;
    count_options.initial_samples = 64 + 16 * static_cast<int>(all.size());
    const auto counted = count_roots_in_disc<Scalar>([this](const C& s) { return raw(s); }, C(0), radius, true, count_options);
    if (!(counted.status == Status::converged && counted.count == static_cast<int>(all.size()))) return false;
    out_.radius = radius;
    out_.found_in_disc = counted.count;
    out_.counted_in_disc = counted.count;
    accept(all, all.size());
    out_.message = "certified: the chain has " + std::to_string(all.size()) +
                   " eigenvalues in all (no beams), found and counted in |s| < " + std::to_string(static_cast<double>(radius));
    return true;
  }

  /// The first n roots are certified when the argument principle counts exactly n in a disc
  /// whose radius lies halfway between the n-th root's magnitude and the next.
  bool certify_first(const std::vector<Root<Scalar>>& all, std::size_t n) {
    using std::abs;
    return certify_first(all, n, (abs(all[n - 1].value) + abs(all[n].value)) / 2);
  }

  /// The first n roots certified by a count in |s| < radius.
  bool certify_first(const std::vector<Root<Scalar>>& all, std::size_t n, Scalar radius) {
    using std::sqrt;
    if (!(radius < count_limit_)) {  // a damped beam's singularity is near: no count is valid there
      beyond_count_limit_ = true;
      out_.radius = radius;
      out_.found_in_disc = static_cast<int>(n);
      out_.counted_in_disc = std::nullopt;
      return false;
    }
    RootCountOptions<Scalar> count_options;
    // the phase winds once per root inside and about once per pi of beta_total along the arc
    // the arc term is capped before the cast: a radius set by a huge non-beam root (a stiff spring
    // on a tiny mass) would overflow the int; bisection still refines wherever the phase jumps
    const Scalar arc_samples = Scalar(4) * g_ * sqrt(radius);
    count_options.initial_samples = 32 + 4 * static_cast<int>(n) +
                                    (arc_samples < Scalar(kMaxArcSamples) ? static_cast<int>(arc_samples) : kMaxArcSamples);
    const auto counted = count_roots_in_disc<Scalar>([this](const C& s) { return raw(s); }, C(0), radius, true, count_options);
    out_.radius = radius;
    out_.found_in_disc = static_cast<int>(n);
    out_.counted_in_disc = counted.status == Status::converged ? std::optional<int>(counted.count) : std::nullopt;
    if (!(counted.status == Status::converged && counted.count == static_cast<int>(n))) return false;
    accept(all, n);
    out_.message = "certified: " + std::to_string(n) + " roots found and counted in |s| < " +
                   std::to_string(static_cast<double>(radius));
    return true;
  }

  /// The first n roots, with their residuals, as the certified result.
  void accept(const std::vector<Root<Scalar>>& all, std::size_t n) {
    out_.certified = true;
    out_.status = Status::converged;
    out_.roots.clear();
    for (std::size_t k = 0; k < n; ++k) out_.roots.push_back(with_residual(all[k]));
  }

  Root<Scalar> with_residual(Root<Scalar> r) const {
    r.residual = residual_(r.value);
    return r;
  }

  /// Not certified: what was found, ordered, with the shortfall.
  RootSet<Scalar> report_uncertified() {
    std::vector<Root<Scalar>> all = with_conjugates(found_, zero_multiplicity_);
    if (static_cast<int>(all.size()) > options_.count) all.resize(static_cast<std::size_t>(options_.count));
    for (const auto& r : all) out_.roots.push_back(with_residual(r));
    out_.status = Status::max_iterations;
    if (beyond_count_limit_) {
      out_.message = "not certified: the " + std::to_string(out_.found_in_disc) + " roots need a count in |s| < " +
                     std::to_string(static_cast<double>(out_.radius)) +
                     ", beyond half the distance to the essential singularity of a damped beam (s = -1/damping_time = " +
                     std::to_string(static_cast<double>(-2 * count_limit_)) +
                     ", where infinitely many overdamped roots accumulate): counts are valid only in |s| < " +
                     std::to_string(static_cast<double>(count_limit_)) + " (ask for fewer eigenvalues or a smaller damping_time)";
      return std::move(out_);
    }
    out_.message = "not certified after " + std::to_string(options_.max_rounds) + " seeding rounds: found " +
                   std::to_string(out_.found_in_disc) + " roots in |s| < " + std::to_string(static_cast<double>(out_.radius)) +
                   ", the argument principle counts " +
                   std::to_string(out_.counted_in_disc ? *out_.counted_in_disc : -1);
    return std::move(out_);
  }

  const BasicChain<Scalar>& chain_;
  F& f_;
  R& residual_;
  const RootSearchOptions<Scalar>& options_;
  const Scalar g_;
  /// counts (argument principle) only in |s| < this: half the smallest 1/damping_time of the
  /// chain's beams (infinite without damped beams), so the contour stays far from s = -1/c
  const Scalar count_limit_ = count_radius_limit(chain_);
  bool beyond_count_limit_ = false;
  Scalar omega1_ = 0;
  int zero_multiplicity_ = 0;
  std::vector<Root<Scalar>> found_;   ///< upper half plane and real axis, excluding the origin
  std::vector<Root<Scalar>> nearby_;  ///< the found roots deflated in the current run
  Scalar phi_max_ = 0;                ///< seeds up to this mode count
  int seeded_to_ = 0;                 ///< seeds j/2 for j <= seeded_to_ have been run
  bool grid_done_ = false;
  RootSet<Scalar> out_;
};

}  // namespace detail

/// \brief The first N eigenvalues of a chain by another formulation of its characteristic
/// function (the benchmark uses it for the plain product).
///
/// The same search as find_eigenvalues; the chain supplies the frequency scale of the seeds
/// and the reported residuals.
/// \param chain the arm
/// \param characteristic_function f: Complex<Scalar> (1/time) -> ScaledComplex<Scalar>, zero
///   exactly at the eigenvalues
/// \param options count N and the search's options
/// \return as find_eigenvalues
template <class Scalar, class F>
RootSet<Scalar> find_eigenvalues_of(const BasicChain<Scalar>& chain, F&& characteristic_function,
                                    const RootSearchOptions<Scalar>& options = {}) {
  auto residual = [&chain](const Complex<Scalar>& s) { return characteristic(chain, s).relative; };
  return detail::EigenvalueSearch<Scalar, std::remove_reference_t<F>, decltype(residual)>(chain, characteristic_function, residual,
                                                                                          options)
      .run();
}

/// \brief The same search on a characteristic function that is not the chain's own (a closed
/// loop around it: plant/plant_characteristic.hpp), with its own residual.
/// \param chain the arm under the function (its beams set the frequency scale of the seeds)
/// \param characteristic_function f: Complex<Scalar> (1/time) -> ScaledComplex<Scalar>, entire,
///   zero exactly at the eigenvalues
/// \param residual r: Complex<Scalar> -> Scalar, the dimensionless residual of f at a point
///   (0 at an exact zero), reported with each root and used to recognise a root at s = 0
/// \param options count N and the search's options
/// \return as find_eigenvalues
template <class Scalar, class F, class R>
RootSet<Scalar> find_eigenvalues_of(const BasicChain<Scalar>& chain, F&& characteristic_function, R&& residual,
                                    const RootSearchOptions<Scalar>& options) {
  return detail::EigenvalueSearch<Scalar, std::remove_reference_t<F>, std::remove_reference_t<R>>(chain, characteristic_function,
                                                                                                  residual, options)
      .run();
}

/// \brief The first N eigenvalues (roots of det P_h(s), eq. 8) of a chain by magnitude,
/// certified by a count: the Wittrick-Williams count on a conservative chain, the argument
/// principle otherwise.
///
/// Method on a conservative chain (is_conservative: no damper, no velocity feedback, no negative
/// joint stiffness), unless options.certificate asks for the contour: the eigenvalues are
/// s = +-i omega, the count of natural frequencies below omega (one sweep of the dynamic
/// stiffness) brackets each, a safeguarded false position on D(i omega) along the axis solves
/// it, and the count at a radius between the N-th root and the next certifies the set
/// (detail::eigenvalues_by_count, find_natural_frequencies). Rigid-body motions come from the
/// chain's kinematics as double roots at 0, checked against D(0). If the count cannot certify
/// (a flexible frequency below its resolution of rigid motions, 1e-6 omega1; a massless
/// mechanism; kinematics and D(0) disagreeing), `automatic` falls back to the contour and says
/// so in the message (the evaluations then include the count's). Seeds are not used there.
///
/// Method otherwise: Muller runs seeded along the imaginary axis (where lightly damped modes
/// lie), along the real axis (overdamped and unstable real roots) and, if the count demands, on
/// a polar grid of the upper half plane; each run deflates the nearby roots already found so
/// that it cannot return to them. Roots of real chains come in conjugate pairs, so only Im s >= 0
/// is searched. Roots at s = 0 are counted by the argument principle in a tiny disc and divided
/// out exactly. The result is certified when the argument principle counts as many roots in
/// |s| < R as were found, with R between the N-th root and the next.
/// \param chain the arm (any units; the eigenvalues are in 1/time of those units)
/// \param options N (`count`, default 10: a conjugate pair cut by N is completed, so up to
///   N + 1 roots come back), the certificate (default automatic) and the search's tolerances
/// \return the roots by |s|, then Im s (conjugates adjacent), each with its dimensionless
///   residual and iterations; `certificate` says which count was taken; `certified` and
///   Status::converged when the count agrees, otherwise another status and a message saying
///   what was found and counted. Non-convergence is reported, never thrown.
/// \throws invalid_argument if count < 1, if the chain's frequency scale is out of range, or if
///   options.certificate is wittrick_williams and the chain is not conservative (the reason named)
/// \code
/// const Chain arm({RotaryJoint{}, Beam{1.0, 1.0, 1.0}}, Boundary::free, Boundary::free);
/// const RootSet<double> roots = find_eigenvalues(arm, {});  // the first 10 by |s|
/// if (roots.certified)
///   for (const auto& r : roots.roots) std::cout << r.value << " (rad/s)\n";
/// \endcode
template <class Scalar>
RootSet<Scalar> find_eigenvalues(const BasicChain<Scalar>& chain, const RootSearchOptions<Scalar>& options = {}) {
  FLEXARM_CHECK(options.count >= 1, "count", "must be at least 1");
  // the contour (reached with automatic or argument_principle only: a forced count never takes it)
  auto contour = [&chain, &options] {
    return find_eigenvalues_of(
        chain, [&chain](const Complex<Scalar>& s) { return characteristic_value(chain, s); }, options);
  };
  if (options.certificate == Certificate::argument_principle) return contour();
  const ConservativeCheck check = is_conservative(chain);
  if (!check) {
    FLEXARM_CHECK(options.certificate != Certificate::wittrick_williams, "certificate",
                  "wittrick_williams needs a conservative chain: " << check.reason);
    return contour();
  }
  RootSet<Scalar> counted = detail::eigenvalues_by_count(chain, options.count);
  if (counted.certified || options.certificate == Certificate::wittrick_williams) return counted;
  RootSet<Scalar> out = contour();
  out.evaluations += counted.evaluations;
  out.message += " (the argument principle, after the Wittrick-Williams count could not certify: " + counted.message + ")";
  return out;
}

}  // namespace flexarm
