// SPDX-License-Identifier: MIT
/// \file
/// \brief Exact time responses of a plant's sensors: certified poles, exact residues and an exact
/// quasi-static remainder (issue 14, items 1-2).
///
/// Method. G(s) (response/transfer_function.hpp) is meromorphic; its poles are the eigenvalues of
/// the chain (roots/search.hpp). With the N roots certified in the disc |s| < R,
///
///   G(s) = sum over the roots of their principal parts  +  E(s),   E analytic in |s| < R,
///
/// and E(s) = e_0 + e_1 s + e_2 s^2 + ... near s = 0. Both come from the exact G, not from a fit:
/// the principal part at a root lambda (Laurent coefficients c_{-j}) by the trapezoid rule on a
/// small circle around it, and the Taylor coefficients e_j of E by the trapezoid rule on a circle
/// around the origin inside the first nonzero root. For a function analytic in an annulus the
/// trapezoid rule converges geometrically, like (circle radius / distance to the nearest other
/// singularity)^samples; the radii are 0.4 of that distance, so ~digits / log2(2.5) samples reach
/// the working precision.
///
/// In the time domain a simple root contributes c e^{lambda t}, a root at s = 0 of multiplicity
/// q (rigid-body motion) c_{-j} t^{j-1} / (j-1)!, and the remainder the quasi-static terms
/// e_j u^{(j)}(t) of the input u: the omitted (fast) modes follow the input instead of being
/// dropped. The static value is therefore exact (G(0) = G_N(0) + e_0) whatever N is, and what is
/// left is only the ringing of the omitted modes, excited where u or one of its derivatives
/// jumps. For a jump J in u^{(n)} that ringing has the size |J| sum |c| / |lambda|^{n+1} over the
/// omitted roots, estimated from the e_j (for a step it is exactly e_0 at t = 0+: the response
/// starts at e_0 instead of 0); it falls fast with N for smooth commands (n = 3 for the quintic
/// point-to-point move).
///
/// The input is piecewise polynomial with impulses at the break points (steps, ramps, impulses,
/// the quintic point-to-point move, a joint command through the joint's gains). Each modal
/// coordinate is propagated exactly from break point to break point with the phi-functions of
/// exponential integrators, phi_k(z) = sum_i z^i / (i + k)!, so nothing grows like t^n even over
/// thousands of periods.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flexarm/detail/tolerances.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/response/transfer_function.hpp"
#include "flexarm/roots/search.hpp"

namespace flexarm {

// --- inputs ----------------------------------------------------------------------------------

/// One piece of an input signal: from `start` to the next piece's start (or for ever),
/// u(t) = sum_n taylor[n] (t - start)^n / n!, and an impulse `impulse` delta(t - start) at start.
template <class Scalar>
struct InputPiece {
  Scalar start = 0;            ///< time at which the piece begins (time)
  std::vector<Scalar> taylor;  ///< u, u', u'', ... at start^+ (units of the actuator / time^n)
  Scalar impulse = 0;          ///< weight of delta(t - start) (units of the actuator x time)
};

/// The input u(t) of one actuator (0 before the first piece). Pieces start at strictly
/// increasing times >= 0; each polynomial has degree at most kMaxInputOrder.
template <class Scalar>
struct BasicInputSignal {
  static constexpr int kMaxInputOrder = 8;
  std::size_t actuator = 0;  ///< index into the plant's actuators
  std::vector<InputPiece<Scalar>> pieces;
};
using InputSignal = BasicInputSignal<double>;

/// A unit impulse (amplitude x delta(t)) of actuator `actuator`.
template <class Scalar>
BasicInputSignal<Scalar> impulse_input(std::size_t actuator, Scalar amplitude = Scalar(1)) {
  return {actuator, {{Scalar(0), {}, amplitude}}};
}
/// A step of height `amplitude` at t = 0.
template <class Scalar>
BasicInputSignal<Scalar> step_input(std::size_t actuator, Scalar amplitude = Scalar(1)) {
  return {actuator, {{Scalar(0), {amplitude}, Scalar(0)}}};
}
/// A ramp u = slope t from t = 0.
template <class Scalar>
BasicInputSignal<Scalar> ramp_input(std::size_t actuator, Scalar slope) {
  return {actuator, {{Scalar(0), {Scalar(0), slope}, Scalar(0)}}};
}

namespace detail {
/// Taylor coefficients at 0 and at T of the quintic point-to-point profile
/// r(t) = A (10 x^3 - 15 x^4 + 6 x^5), x = t / T (r, r', r'' vanish at both ends), and of r'.
template <class Scalar>
std::vector<Scalar> quintic_start(Scalar amplitude, Scalar duration, bool derivative) {
  const Scalar t3 = duration * duration * duration;
  std::vector<Scalar> r = {0, 0, 0, Scalar(60) * amplitude / t3, Scalar(-360) * amplitude / (t3 * duration),
                           Scalar(720) * amplitude / (t3 * duration * duration)};
  if (derivative) {
    r.erase(r.begin());
    r.push_back(Scalar(0));
  }
  return r;
}
template <class Scalar>
void check_duration(Scalar duration) {
  check_positive(duration, "duration");
}
}  // namespace detail

/// The smooth point-to-point move of actuator `actuator` from 0 to `amplitude` over [0, duration]:
/// the quintic A (10 x^3 - 15 x^4 + 6 x^5), x = t / duration, whose first and second derivatives
/// vanish at both ends (its third derivative jumps by 60 A / duration^3 there).
/// \throws invalid_argument naming "duration" unless it is finite and positive
template <class Scalar>
BasicInputSignal<Scalar> smooth_step_input(std::size_t actuator, Scalar amplitude, Scalar duration) {
  detail::check_duration(duration);
  return {actuator,
          {{Scalar(0), detail::quintic_start(amplitude, duration, false), Scalar(0)}, {duration, {amplitude}, Scalar(0)}}};
}

/// The torque of a command r(t) of the angle of joint `actuator` through the joint's own loop
/// u = -kp (theta - r) - kv (theta' - r'), i.e. the added torque kp r + kv r' (the paper's
/// collocated loop, sec. 4.3.1). r is a step of height `amplitude` when duration is 0 (then the
/// torque holds an impulse kv amplitude at t = 0), else the quintic move over [0, duration].
/// \throws invalid_argument if the actuator is not a joint torque ("actuator") or the duration
///   is negative or not finite ("duration")
template <class Scalar>
BasicInputSignal<Scalar> joint_command_input(const BasicPlant<Scalar>& plant, std::size_t actuator, Scalar amplitude,
                                             Scalar duration = Scalar(0)) {
  FLEXARM_CHECK(actuator < plant.actuators().size(), "actuator",
                "actuator " << actuator << " does not exist (the plant has " << plant.inputs() << ")");
  const auto& a = plant.actuators()[actuator];
  FLEXARM_CHECK(a.kind == ActuatorKind::joint_torque, "actuator", "a joint command needs a joint torque actuator");
  check_nonnegative(duration, "duration");
  const auto& joint = plant.chain().joint(a.element, "actuator");
  const Scalar kp = joint.position_gain, kv = joint.velocity_gain;
  if (duration == Scalar(0)) return {actuator, {{Scalar(0), {kp * amplitude}, kv * amplitude}}};
  std::vector<Scalar> taylor = detail::quintic_start(amplitude, duration, false);
  const std::vector<Scalar> rate = detail::quintic_start(amplitude, duration, true);
  for (std::size_t n = 0; n < taylor.size(); ++n) taylor[n] = kp * taylor[n] + kv * rate[n];
  return {actuator, {{Scalar(0), taylor, Scalar(0)}, {duration, {kp * amplitude}, Scalar(0)}}};
}

// --- the expansion ---------------------------------------------------------------------------

template <class Scalar>
struct PoleExpansionOptions {
  /// N: the roots of smallest magnitude used (a conjugate pair cut by N is completed). The
  /// truncation error of a smooth command falls fast with N; that of a step or an impulse
  /// only as fast as the omitted residues (see TimeResponse::error_estimate).
  int count = 20;
  /// The root search (its `count` is replaced by the one above).
  RootSearchOptions<Scalar> search{};
  /// q: the quasi-static terms e_0 u + e_1 u' + ... + e_q u^{(q)} of the remainder used (0..8).
  int remainder_order = 2;
  /// Points per contour; 0 takes digits / log2(2.5) + 8 (48 for double, 57 for long double).
  int samples = 0;
};

/// The principal part of G at one root (or a conjugate pair of roots).
template <class Scalar>
struct PoleTerm {
  Complex<Scalar> pole;  ///< lambda (1/time); the upper member of a pair
  bool pair = false;     ///< the term stands for lambda and conj(lambda) (coefficients conjugated)
  int multiplicity = 1;  ///< q: roots at s = 0 may be multiple (rigid-body motion), others are simple
  /// laurent[j - 1] = c_{-j}, p x m: G(s) ~ sum_j c_{-j} / (s - lambda)^j near lambda.
  std::vector<ComplexMatrix<Scalar>> laurent;
  Scalar radius = 0;  ///< of the contour (0.4 of the distance to the nearest other singularity)
};

/// G(s) = sum of the terms' principal parts + E(s), E(s) = sum_j remainder[j] s^j in |s| < radius.
template <class Scalar>
struct PoleExpansion {
  static constexpr int kRemainderTerms = BasicInputSignal<Scalar>::kMaxInputOrder + 2;
  RootSet<Scalar> roots;  ///< the certified poles (with their certificate)
  std::vector<PoleTerm<Scalar>> terms;
  /// e_j = E^{(j)}(0) / j!, p x m (real for a real plant; kept complex, the imaginary part is rounding).
  std::vector<ComplexMatrix<Scalar>> remainder;
  int remainder_order = 2;      ///< q of the options: e_0 .. e_q are used in responses
  Scalar remainder_radius = 0;  ///< of the contour that gave the e_j
  int poles_used = 0;           ///< roots used, with multiplicity and conjugates
  int evaluations = 0;          ///< exact G evaluations of the contours
  int outputs = 0, inputs = 0;
  bool certified = false;  ///< the roots' certificate (all roots in |s| < roots.radius are used)
  Status status = Status::failed;
  std::string message;
};

namespace detail {

/// phi_k(z) = sum_{i >= 0} z^i / (i + k)! (phi_0 = e^z, phi_{k+1}(z) = (phi_k(z) - 1/k!) / z):
/// t^{k} phi_k(lambda t) is the response of 1/(s - lambda) to t^{k-1} / (k-1)!. The series is
/// used for |z| < k + 1 (its terms shrink from the first, so it loses at most a few digits),
/// the upward recurrence from e^z otherwise (there each step damps errors by ~ j / |z| < 1).
template <class Scalar>
Complex<Scalar> phi(int k, const Complex<Scalar>& z) {
  using std::abs;
  using std::exp;
  using C = Complex<Scalar>;
  if (k == 0) return exp(z);
  if (abs(z) < Scalar(k + 1)) {
    Scalar inverse_factorial = 1;
    for (int i = 2; i <= k; ++i) inverse_factorial /= Scalar(i);
    C term(inverse_factorial), sum(0);
    for (int i = 0; i < detail::Tolerances<Scalar>::phi_series_terms(); ++i) {
      sum += term;
      if (abs(term) <= detail::Tolerances<Scalar>::series_tolerance() * abs(sum)) break;
      term *= z / Scalar(i + k + 1);
    }
    return sum;
  }
  C value = exp(z);
  Scalar inverse_factorial = 1;  // 1 / j!
  for (int j = 0; j < k; ++j) {
    value = (value - inverse_factorial) / z;
    inverse_factorial /= Scalar(j + 1);
  }
  return value;
}

/// The expansion's state and its named steps; pole_expansion runs it.
template <class Scalar>
class ExpansionBuilder {
 public:
  using C = Complex<Scalar>;
  using Matrix = ComplexMatrix<Scalar>;

  ExpansionBuilder(const BasicPlant<Scalar>& plant, const PoleExpansionOptions<Scalar>& options)
      : plant_(plant), options_(options) {
    FLEXARM_CHECK(plant.outputs() > 0, "sensors", "at least one sensor is needed");
    FLEXARM_CHECK(plant.inputs() > 0, "actuators", "at least one actuator is needed");
    FLEXARM_CHECK(options.count >= 1, "count", "must be at least 1 (the disc would hold no pole)");
    FLEXARM_CHECK(options.remainder_order >= 0 && options.remainder_order <= BasicInputSignal<Scalar>::kMaxInputOrder,
                  "remainder_order", "must be in 0.." << BasicInputSignal<Scalar>::kMaxInputOrder);
    FLEXARM_CHECK(options.samples == 0 || options.samples >= 8, "samples", "must be 0 (automatic) or at least 8");
    samples_ = options.samples > 0 ? options.samples : detail::Tolerances<Scalar>::expansion_samples();
    out_.outputs = plant.outputs();
    out_.inputs = plant.inputs();
    out_.remainder_order = options.remainder_order;
  }

  /// The driver: the certified roots, the principal part at each, the remainder's Taylor
  /// coefficients; a failed step says what failed in the status and the message.
  PoleExpansion<Scalar> run() {
    find_roots();
    if (!group_roots()) return std::move(out_);
    for (auto& term : out_.terms)
      if (!principal_part(term)) return std::move(out_);
    if (!remainder()) return std::move(out_);
    out_.status = out_.certified ? Status::converged : Status::max_iterations;
    out_.message = (out_.certified ? "certified: " : "NOT certified (the roots' count failed; poles may be missing): ") +
                   std::to_string(out_.poles_used) + " poles in |s| < " +
                   std::to_string(static_cast<double>(out_.roots.radius)) + ", remainder to order " +
                   std::to_string(out_.remainder_order) + "; " + out_.roots.message;
    return std::move(out_);
  }

 private:
  // --- roots -----------------------------------------------------------------------------

  void find_roots() {
    RootSearchOptions<Scalar> search = options_.search;
    search.count = options_.count;
    out_.roots = find_eigenvalues(plant_, search);  // the closed loop with any output feedback
    out_.certified = out_.roots.certified;
    out_.poles_used = static_cast<int>(out_.roots.roots.size());
  }

  /// One term per distinct root: the zeros together, each pair once (upper member), each real
  /// root alone. A repeated nonzero root cannot come out of a certified search (the count would
  /// disagree); it is refused rather than expanded wrongly.
  bool group_roots() {
    using std::abs;
    const auto& roots = out_.roots.roots;
    int zeros = 0;
    for (const auto& r : roots) {
      if (r.value == C(0)) {
        ++zeros;
        continue;
      }
      if (r.value.imag() < Scalar(0) && has_root(std::conj(r.value))) continue;
      const C upper = r.value.imag() < Scalar(0) ? std::conj(r.value) : r.value;
      for (const auto& t : out_.terms)
        if (abs(t.pole - upper) <= detail::Tolerances<Scalar>::expansion_repeated_pole() * abs(upper))
          return fail("a repeated eigenvalue at s = " + describe(upper) + " (only s = 0 may be a multiple pole here)");
      PoleTerm<Scalar> term;
      term.pole = upper;
      term.pair = upper.imag() > Scalar(0);
      out_.terms.push_back(term);
    }
    if (zeros > 0) {
      PoleTerm<Scalar> term;
      term.pole = C(0);
      term.multiplicity = zeros;
      out_.terms.insert(out_.terms.begin(), term);
    }
    if (out_.terms.empty()) return fail("the root search returned no roots: " + out_.roots.message);
    return true;
  }

  bool has_root(const C& value) const {
    for (const auto& r : out_.roots.roots)
      if (r.value == value) return true;
    return false;
  }

  /// Distance from `z` to the nearest root other than those at `z` itself, and to the edge of
  /// the certified disc (roots outside lie beyond it).
  Scalar clearance(const C& z) const {
    using std::abs;
    Scalar d = std::numeric_limits<Scalar>::infinity();
    for (const auto& r : out_.roots.roots)
      if (r.value != z) d = std::min(d, abs(r.value - z));
    if (out_.certified) d = std::min(d, out_.roots.radius - abs(z));
    if (!(d < std::numeric_limits<Scalar>::infinity())) d = std::max(abs(z), out_.roots.radius);  // a lone root
    return d;
  }

  // --- contours --------------------------------------------------------------------------

  /// The unit-circle sample points, offset by half a step (no sample on the real axis).
  C unit_point(int m) const {
    using std::cos;
    using std::sin;
    const Scalar pi = Scalar(3.14159265358979323846264338327950288L);
    const Scalar angle = Scalar(2) * pi * (Scalar(m) + Scalar(0.5)) / Scalar(samples_);
    return C(cos(angle), sin(angle));
  }

  std::optional<Matrix> evaluate(const C& s) {
    ++out_.evaluations;
    return detail::try_transfer_function(plant_, s);
  }

  /// c_{-j} = (1 / 2 pi i) int G(s) (s - lambda)^{j-1} ds = mean over the circle of G (r w)^j.
  bool principal_part(PoleTerm<Scalar>& term) {
    const Scalar d = clearance(term.pole);
    if (!(d > Scalar(0))) return fail("no room for a contour around s = " + describe(term.pole));
    term.radius = detail::Tolerances<Scalar>::expansion_contour_ratio() * d;
    term.laurent.assign(static_cast<std::size_t>(term.multiplicity), Matrix::Zero(out_.outputs, out_.inputs));
    for (int m = 0; m < samples_; ++m) {
      const C offset = term.radius * unit_point(m);
      const auto g = evaluate(term.pole + offset);
      if (!g) return fail("G is singular on the contour around s = " + describe(term.pole) + " (a root missed?)");
      C power(1);
      for (int j = 1; j <= term.multiplicity; ++j) {
        power *= offset;
        term.laurent[static_cast<std::size_t>(j - 1)] += *g * power;
      }
    }
    for (auto& c : term.laurent) {
      c /= Scalar(samples_);
      if (term.pole.imag() == Scalar(0)) c = c.real().template cast<C>();  // real on the real axis
    }
    return true;
  }

  /// The sum of the principal parts at s.
  Matrix principal_sum(const C& s) const {
    Matrix sum = Matrix::Zero(out_.outputs, out_.inputs);
    for (const auto& t : out_.terms) {
      const C a = Scalar(1) / (s - t.pole);
      C power(1);
      for (const auto& c : t.laurent) {
        power *= a;
        sum += c * power;
      }
      if (t.pair) {
        const C b = Scalar(1) / (s - std::conj(t.pole));
        power = C(1);
        for (const auto& c : t.laurent) {
          power *= b;
          sum += c.conjugate() * power;
        }
      }
    }
    return sum;
  }

  /// e_j = (1 / 2 pi i) int E(s) / s^{j+1} ds on |s| = rho, rho = 0.4 of the smallest nonzero
  /// root's magnitude (or of the disc when only s = 0 is a root): E = G - principal parts is
  /// analytic in |s| < R, so the rule converges like (rho / R)^samples.
  bool remainder() {
    using std::abs;
    Scalar first = out_.certified ? out_.roots.radius : Scalar(0);
    for (const auto& r : out_.roots.roots)
      if (r.value != C(0)) first = first > Scalar(0) ? std::min(first, abs(r.value)) : abs(r.value);
    if (!(first > Scalar(0))) return fail("no room for the remainder's contour");
    const Scalar rho = detail::Tolerances<Scalar>::expansion_contour_ratio() * first;
    out_.remainder_radius = rho;
    const int terms = PoleExpansion<Scalar>::kRemainderTerms;
    out_.remainder.assign(static_cast<std::size_t>(terms), Matrix::Zero(out_.outputs, out_.inputs));
    for (int m = 0; m < samples_; ++m) {
      const C w = unit_point(m);
      const auto g = evaluate(rho * w);
      if (!g) return fail("G is singular on the remainder's contour (a root missed?)");
      const Matrix e = *g - principal_sum(rho * w);
      C power(1);
      for (int j = 0; j < terms; ++j) {
        out_.remainder[static_cast<std::size_t>(j)] += e * power;
        power /= rho * w;
      }
    }
    for (auto& e : out_.remainder) e = (e / Scalar(samples_)).real().template cast<C>();
    return true;
  }

  bool fail(const std::string& why) {
    out_.status = Status::failed;
    out_.message = why + "; roots: " + out_.roots.message;
    return false;
  }

  static std::string describe(const C& s) {
    using std::abs;
    return std::to_string(static_cast<double>(s.real())) + (s.imag() < Scalar(0) ? " - " : " + ") +
           std::to_string(static_cast<double>(abs(s.imag()))) + "i";
  }

  const BasicPlant<Scalar>& plant_;
  const PoleExpansionOptions<Scalar>& options_;
  int samples_ = 0;
  PoleExpansion<Scalar> out_;
};

}  // namespace detail

/// \brief The plant's G(s) as certified poles with exact principal parts plus an exact
/// remainder E(s) = sum_j e_j s^j (the expansion behind time_response).
/// \param plant the chain with its sensors and actuators (at least one of each); joint feedback
///   is the chain's joints' position_gain / velocity_gain (the closed loop)
/// \param options N (count), the root search, the remainder order q and the contour samples
/// \return the terms, the e_j, the roots with their certificate; Status::converged when the
///   roots are certified, Status::max_iterations when they are not (the expansion is still
///   built, and the message says so), Status::failed when a contour could not be evaluated or a
///   nonzero root is repeated
/// \throws invalid_argument for a plant without sensors ("sensors") or actuators ("actuators"),
///   count < 1 ("count"), a remainder order outside 0..8 ("remainder_order"), samples in 1..7
template <class Scalar>
PoleExpansion<Scalar> pole_expansion(const BasicPlant<Scalar>& plant, const PoleExpansionOptions<Scalar>& options = {}) {
  return detail::ExpansionBuilder<Scalar>(plant, options).run();
}

// --- responses -------------------------------------------------------------------------------

/// Sensor responses y(t) on a time grid, with their own check.
template <class Scalar>
struct TimeResponse {
  using RealMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using RealVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  std::vector<Scalar> times;  ///< as given (time)
  RealMatrix outputs;         ///< p x times: sensor i at times[k] (units of sensor i)
  /// Per sensor: the estimated size of what the N poles and the remainder leave out, the
  /// ringing of the omitted modes, sum over the input's jumps J in u^{(n)} of
  /// |J| max(|e_n|, sqrt(|e_{n-1} e_{n+1}|)) (for a step |e_0|: exactly the error at t = 0+), for an impulse the size of the outermost pole term
  /// used (the first omitted ones are of its size), plus max |e_{q+1} u^{(q+1)}| (the first
  /// quasi-static term not used). An estimate, not a bound.
  RealVector error_estimate;
  /// Per sensor: max over the grid of the quasi-static remainder's part of y (what the plain
  /// truncated modal sum would have missed).
  RealVector remainder_size;
  int poles_used = 0;
  Scalar radius = 0;       ///< of the certified disc (1/time)
  bool certified = false;  ///< the poles' certificate
  Status status = Status::failed;
  std::string message;
};

namespace detail {

/// The size of sum over the omitted roots of |c| / |lambda|^{n+1}, the ringing per unit jump in
/// u^{(n)}, from the e_j = -sum c / lambda^{j+1}: |e_n| alone misses the part in quadrature (for
/// an undamped chain E is even, so e_n = 0 for odd n while the ringing is not), and by
/// Cauchy-Schwarz sqrt(|e_{n-1}| |e_{n+1}|) bounds it when the terms have one sign; the larger
/// of the two.
template <class Scalar>
Scalar ringing(const PoleExpansion<Scalar>& expansion, int n, int sensor, int actuator) {
  using std::abs;
  using std::sqrt;
  auto e = [&](int j) { return abs(expansion.remainder[static_cast<std::size_t>(j)](sensor, actuator).real()); };
  return n >= 1 ? std::max(e(n), sqrt(e(n - 1) * e(n + 1))) : e(n);
}

/// Validates the input against the expansion: actuator, pieces, orders, finite values.
template <class Scalar>
void check_input(const BasicInputSignal<Scalar>& input, int inputs) {
  FLEXARM_CHECK(input.actuator < static_cast<std::size_t>(inputs), "actuator",
                "actuator " << input.actuator << " does not exist (the plant has " << inputs << ")");
  FLEXARM_CHECK(!input.pieces.empty(), "pieces", "the input needs at least one piece");
  for (std::size_t i = 0; i < input.pieces.size(); ++i) {
    const auto& p = input.pieces[i];
    const std::string field = "pieces/" + std::to_string(i);
    check_nonnegative(p.start, field + "/start");
    if (i > 0)
      FLEXARM_CHECK(p.start > input.pieces[i - 1].start, field + "/start", "must be after the previous piece's start");
    FLEXARM_CHECK(static_cast<int>(p.taylor.size()) <= BasicInputSignal<Scalar>::kMaxInputOrder + 1, field + "/taylor",
                  "at most " << BasicInputSignal<Scalar>::kMaxInputOrder + 1 << " coefficients (degree "
                             << BasicInputSignal<Scalar>::kMaxInputOrder << ")");
    for (std::size_t n = 0; n < p.taylor.size(); ++n) check_finite(p.taylor[n], field + "/taylor/" + std::to_string(n));
    check_finite(p.impulse, field + "/impulse");
  }
}

/// u^{(j)} at start + dt of a piece: sum_{n >= j} taylor[n] dt^{n-j} / (n-j)!.
template <class Scalar>
Scalar derivative_at(const InputPiece<Scalar>& p, int j, Scalar dt) {
  Scalar sum = 0, power = 1;  // dt^{n-j} / (n-j)!
  for (int n = j; n < static_cast<int>(p.taylor.size()); ++n) {
    sum += p.taylor[static_cast<std::size_t>(n)] * power;
    power *= dt / Scalar(n - j + 1);
  }
  return sum;
}

/// The modal coordinates of one term driven by u: for a simple root x' = lambda x + u; for the
/// root at 0 of multiplicity q the repeated integrals U_1 = int u, ..., U_q. Propagated exactly
/// over a polynomial piece by phi-functions (powers for lambda = 0).
template <class Scalar>
class ModalCoordinates {
 public:
  using C = Complex<Scalar>;
  ModalCoordinates(const PoleTerm<Scalar>& term) : term_(&term), x_(static_cast<std::size_t>(term.multiplicity), C(0)) {}

  /// x at start + dt given x at start^+ (after the piece's impulse), over piece p.
  std::vector<C> advance(const std::vector<C>& x0, const InputPiece<Scalar>& p, Scalar dt) const {
    std::vector<C> x(x0.size());
    if (term_->pole == C(0)) {
      // U_j(t) = sum_{l <= j} U_l(start) dt^{j-l} / (j-l)! + sum_n a_n dt^{n+j} / (n+j)!
      for (std::size_t j = 1; j <= x.size(); ++j) {
        C sum(0);
        Scalar power = 1;  // dt^{j-l} / (j-l)!
        for (std::size_t l = j; l >= 1; --l) {
          sum += x0[l - 1] * power;
          power *= dt / Scalar(j - l + 1);
        }
        Scalar mono = power;  // now dt^{j} / j!
        for (std::size_t n = 0; n < p.taylor.size(); ++n) {
          sum += p.taylor[n] * mono;
          mono *= dt / Scalar(n + j + 1);
        }
        x[j - 1] = sum;
      }
      return x;
    }
    const C z = term_->pole * dt;
    C sum = phi<Scalar>(0, z) * x0[0];
    Scalar power = dt;  // dt^{n+1}
    for (std::size_t n = 0; n < p.taylor.size(); ++n) {
      if (p.taylor[n] != Scalar(0)) sum += p.taylor[n] * power * phi<Scalar>(static_cast<int>(n) + 1, z);
      power *= dt;
    }
    x[0] = sum;
    return x;
  }

  /// Adds an impulse of weight w: x (or U_1) jumps by w.
  static void kick(std::vector<C>& x, Scalar w) { x[0] += w; }

  /// The term's contribution to sensor `i` of actuator `k` from coordinates x.
  Scalar output(const std::vector<C>& x, int i, int k) const {
    Scalar y = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      const C v = term_->laurent[j](i, k) * x[j];
      y += term_->pair ? Scalar(2) * v.real() : v.real();
    }
    return y;
  }

  const std::vector<C>& zero() const { return x_; }

 private:
  const PoleTerm<Scalar>* term_;
  std::vector<C> x_;
};

}  // namespace detail

/// \brief The sensors' exact response to an input of one actuator, from the pole expansion.
///
/// y(t) = sum over the terms of c x(t) (x the modal coordinates, propagated exactly piece by
/// piece) + sum_{j <= q} e_j u^{(j)}(t) (the remainder: the omitted modes quasi-statically).
/// Zero initial conditions; an impulse at a piece's start acts at that instant (y is taken just
/// after it).
/// \param expansion from pole_expansion (an expansion with Status::failed is refused)
/// \param input the actuator and its piecewise-polynomial signal
/// \param times where y is wanted (time, >= 0, finite, any order)
/// \return outputs p x times.size() and the check: poles used, certificate, error estimate per
///   sensor, the remainder's size; status and message from the expansion
/// \throws invalid_argument naming "times/<k>" for a negative or non-finite time, "actuator",
///   "pieces/<i>/..." for a bad input, "expansion" for a failed expansion
template <class Scalar>
TimeResponse<Scalar> time_response(const PoleExpansion<Scalar>& expansion, const BasicInputSignal<Scalar>& input,
                                   const std::vector<Scalar>& times) {
  using std::abs;
  using C = Complex<Scalar>;
  FLEXARM_CHECK(expansion.status != Status::failed && !expansion.terms.empty(), "expansion",
                "the pole expansion failed: " << expansion.message);
  detail::check_input(input, expansion.inputs);
  for (std::size_t k = 0; k < times.size(); ++k) check_nonnegative(times[k], "times/" + std::to_string(k));
  const int p = expansion.outputs, act = static_cast<int>(input.actuator);
  const auto& pieces = input.pieces;
  const int q = expansion.remainder_order;

  TimeResponse<Scalar> out;
  out.times = times;
  out.outputs = TimeResponse<Scalar>::RealMatrix::Zero(p, static_cast<int>(times.size()));
  out.error_estimate = TimeResponse<Scalar>::RealVector::Zero(p);
  out.remainder_size = TimeResponse<Scalar>::RealVector::Zero(p);
  out.poles_used = expansion.poles_used;
  out.radius = expansion.roots.radius;
  out.certified = expansion.certified;
  out.status = expansion.status;
  out.message = expansion.message;

  // the piece each time lies in (-1: before the first)
  std::vector<int> piece_of(times.size(), -1);
  for (std::size_t k = 0; k < times.size(); ++k)
    for (std::size_t i = 0; i < pieces.size() && pieces[i].start <= times[k]; ++i) piece_of[k] = static_cast<int>(i);

  // modal part: coordinates at every piece's start (after its impulse), then at each time
  for (const auto& term : expansion.terms) {
    const detail::ModalCoordinates<Scalar> modal(term);
    std::vector<std::vector<C>> at_start;
    std::vector<C> x = modal.zero();
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (i > 0) x = modal.advance(x, pieces[i - 1], pieces[i].start - pieces[i - 1].start);
      detail::ModalCoordinates<Scalar>::kick(x, pieces[i].impulse);
      at_start.push_back(x);
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (piece_of[k] < 0) continue;
      const auto& piece = pieces[static_cast<std::size_t>(piece_of[k])];
      const auto xt = modal.advance(at_start[static_cast<std::size_t>(piece_of[k])], piece, times[k] - piece.start);
      for (int i = 0; i < p; ++i) out.outputs(i, static_cast<int>(k)) += modal.output(xt, i, act);
    }
  }

  // remainder: sum_{j <= q} e_j u^{(j)}(t), and the first term left out, e_{q+1} u^{(q+1)}
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> neglected = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Zero(p);
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (piece_of[k] < 0) continue;
    const auto& piece = pieces[static_cast<std::size_t>(piece_of[k])];
    const Scalar dt = times[k] - piece.start;
    for (int i = 0; i < p; ++i) {
      Scalar r = 0;
      for (int j = 0; j <= q; ++j)
        r += expansion.remainder[static_cast<std::size_t>(j)](i, act).real() * detail::derivative_at(piece, j, dt);
      out.outputs(i, static_cast<int>(k)) += r;
      out.remainder_size(i) = std::max(out.remainder_size(i), abs(r));
      neglected(i) = std::max(neglected(i), abs(expansion.remainder[static_cast<std::size_t>(q + 1)](i, act).real() *
                                                 detail::derivative_at(piece, q + 1, dt)));
    }
  }

  // ringing of the omitted modes: |J_n e_n| for every jump J_n in u^{(n)} at a piece's start;
  // an impulse is weighed by the outermost term used
  const auto& outer = expansion.terms.back();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const int orders = static_cast<int>(std::max(pieces[i].taylor.size(), i > 0 ? pieces[i - 1].taylor.size() : 0));
    for (int n = 0; n < orders; ++n) {
      const Scalar after = n < static_cast<int>(pieces[i].taylor.size()) ? pieces[i].taylor[static_cast<std::size_t>(n)] : Scalar(0);
      const Scalar before = i > 0 ? detail::derivative_at(pieces[i - 1], n, pieces[i].start - pieces[i - 1].start) : Scalar(0);
      for (int s = 0; s < p; ++s) out.error_estimate(s) += abs(after - before) * detail::ringing(expansion, n, s, act);
    }
    if (pieces[i].impulse != Scalar(0))
      for (int s = 0; s < p; ++s)
        out.error_estimate(s) += abs(pieces[i].impulse) * (outer.pair ? Scalar(2) : Scalar(1)) * abs(outer.laurent[0](s, act));
  }
  out.error_estimate += neglected;
  return out;
}

/// \brief G(0) from the expansion: G_N(0) + e_0 = e_0 - sum c_{-1} / lambda (exact whatever N is).
/// \throws invalid_argument naming "expansion" if s = 0 is a pole (rigid-body motion: no static
///   equilibrium) or the expansion failed
template <class Scalar>
ComplexMatrix<Scalar> static_gain(const PoleExpansion<Scalar>& expansion) {
  FLEXARM_CHECK(expansion.status != Status::failed && !expansion.terms.empty(), "expansion",
                "the pole expansion failed: " << expansion.message);
  ComplexMatrix<Scalar> g = expansion.remainder[0];
  for (const auto& term : expansion.terms) {
    FLEXARM_CHECK(term.pole != Complex<Scalar>(0), "expansion",
                  "s = 0 is a pole (rigid-body motion): there is no static equilibrium under a constant input");
    const ComplexMatrix<Scalar> c = term.laurent[0] / term.pole;
    g -= term.pair ? (c + c.conjugate()).eval() : c;
  }
  return g.real().template cast<Complex<Scalar>>();
}

/// \brief The free response from an initial condition: the static equilibrium under a constant
/// input `amplitude` of actuator `actuator`, held for t < 0 and released at t = 0.
///
/// y(t) = G(0) amplitude - (step response)(t) = -sum over the poles of c amplitude e^{lambda t} /
/// lambda: the released static shape rings in every mode; the remainder cancels (the omitted
/// modes' part of the initial shape rings too, with the size |e_0 amplitude| at t = 0, which is
/// the error estimate).
/// \param expansion from pole_expansion, without a pole at s = 0
/// \param actuator the input that held the plant, \param amplitude its value for t < 0
/// \param times where y is wanted (time, >= 0)
/// \throws invalid_argument as time_response, and naming "expansion" if s = 0 is a pole
template <class Scalar>
TimeResponse<Scalar> release_response(const PoleExpansion<Scalar>& expansion, std::size_t actuator, Scalar amplitude,
                                      const std::vector<Scalar>& times) {
  const ComplexMatrix<Scalar> g0 = static_gain(expansion);
  TimeResponse<Scalar> out = time_response(expansion, step_input<Scalar>(actuator, amplitude), times);
  for (int i = 0; i < out.outputs.rows(); ++i)
    for (int k = 0; k < out.outputs.cols(); ++k)
      out.outputs(i, k) = g0(i, static_cast<int>(actuator)).real() * amplitude - out.outputs(i, k);
  out.remainder_size.setZero();
  return out;
}

/// \brief The sensors' response to a unit step of actuator `actuator` (zero initial state).
/// \param plant the closed loop (joint gains folded into the chain)
/// \param actuator index into plant.actuators()
/// \param times where y is wanted (time, >= 0)
/// \param options N, the search, the remainder order
/// \return as time_response; y(t) -> G(0) (exactly) as t grows for a stable loop
/// \throws invalid_argument as pole_expansion and time_response
/// \code
/// const Plant plant(arm.with_joint_gains(1, kp, kv), {{SensorKind::joint_angle, 1}}, {{ActuatorKind::joint_torque, 1}});
/// const auto y = step_response(plant, 0, std::vector<double>{0.0, 0.5, 1.0});
/// if (y.certified) std::cout << y.outputs(0, 2) << " +- " << y.error_estimate(0) << "\n";
/// \endcode
template <class Scalar>
TimeResponse<Scalar> step_response(const BasicPlant<Scalar>& plant, std::size_t actuator, const std::vector<Scalar>& times,
                                   const PoleExpansionOptions<Scalar>& options = {}) {
  return time_response(pole_expansion(plant, options), step_input<Scalar>(actuator), times);
}

/// \brief The sensors' response to a unit impulse of actuator `actuator`; see step_response.
/// Impulse responses converge only as fast as the omitted residues fall (a collocated angle's
/// residues do not fall at all): the error estimate says how far that is.
template <class Scalar>
TimeResponse<Scalar> impulse_response(const BasicPlant<Scalar>& plant, std::size_t actuator,
                                      const std::vector<Scalar>& times, const PoleExpansionOptions<Scalar>& options = {}) {
  return time_response(pole_expansion(plant, options), impulse_input<Scalar>(actuator), times);
}

}  // namespace flexarm
