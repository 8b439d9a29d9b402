// SPDX-License-Identifier: MIT
// Exact time responses (response/time_response.hpp) against independent truths: a single
// oscillator and a rigid body with a damper (closed forms), the cantilever (the closed-form
// modal sum of cos b cosh b = -1 with its exact static value), the pinned-free beam on a free
// joint (the double pole at s = 0; tan b = tanh b), and the paper's arm (Table 4-2 case 2 and a
// lightly damped variant) against an exact-exponential time integration of the independent
// Hermite FE model of tests/support/fe_model.hpp in long double over more than 100 periods.
#include "flexarm/response/time_response.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "flexarm/design/exact_joint_gains.hpp"
#include "support/fe_model.hpp"
#include "support/paper_example.hpp"
#include "support/scalar_cast.hpp"

using namespace flexarm;

namespace {

using ld = long double;
constexpr ld kPiL = 3.141592653589793238462643383279502884L;

std::vector<double> grid(double t_end, int intervals) {
  std::vector<double> t;
  for (int i = 0; i <= intervals; ++i) t.push_back(t_end * i / intervals);
  return t;
}

template <class Scalar>
Scalar max_abs_difference(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& y, int row,
                          const std::vector<Scalar>& truth) {
  Scalar e = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) e = std::max(e, std::abs(y(row, static_cast<int>(k)) - truth[k]));
  return e;
}

// --- the single oscillator J theta'' + c theta' + k theta = tau -----------------------------

template <class Scalar>
BasicPlant<Scalar> oscillator(Scalar k, Scalar c, Scalar inertia) {
  const BasicChain<Scalar> chain({BasicRotaryJoint<Scalar>{k, c, 0, 0, true}, BasicPointMass<Scalar>{0, inertia}},
                                 Boundary::clamped, Boundary::free);
  return BasicPlant<Scalar>(chain, {{SensorKind::joint_angle, 0, 0, "angle"}, {SensorKind::joint_rate, 0, 0, "rate"}},
                            {{ActuatorKind::joint_torque, 0, 0, "torque"}});
}

/// Step and impulse responses of J x'' + c x' + k x = u, underdamped (textbook closed forms).
struct Oscillator {
  ld k, c, j;
  ld sigma() const { return c / (2 * j); }
  ld wd() const { return std::sqrt(k / j - sigma() * sigma()); }
  ld step(ld t) const { return (1 - std::exp(-sigma() * t) * (std::cos(wd() * t) + sigma() / wd() * std::sin(wd() * t))) / k; }
  ld impulse(ld t) const { return std::exp(-sigma() * t) * std::sin(wd() * t) / (j * wd()); }
  ld impulse_rate(ld t) const {
    return std::exp(-sigma() * t) * (std::cos(wd() * t) - sigma() / wd() * std::sin(wd() * t)) / j;
  }
  /// The response to the quintic move u = A (10 x^3 - 15 x^4 + 6 x^5), x = t / T, then A:
  /// on each piece the polynomial particular solution (undetermined coefficients, solved from
  /// the top degree down) plus the homogeneous solution matching x and x' at the piece's start.
  ld smooth_step(ld t, ld amplitude, ld duration) const {
    std::vector<ld> u = {0, 0, 0, 10 * amplitude / std::pow(duration, 3), -15 * amplitude / std::pow(duration, 4),
                         6 * amplitude / std::pow(duration, 5)};
    auto particular = [&](const std::vector<ld>& a) {  // J p'' + c p' + k p = sum a_i t^i
      std::vector<ld> p(a.size() + 2, 0);
      for (int i = static_cast<int>(a.size()) - 1; i >= 0; --i)
        p[static_cast<std::size_t>(i)] =
            (a[static_cast<std::size_t>(i)] - c * (i + 1) * p[static_cast<std::size_t>(i + 1)] -
             j * (i + 2) * (i + 1) * p[static_cast<std::size_t>(i + 2)]) /
            k;
      return p;
    };
    auto eval = [](const std::vector<ld>& p, ld x, int d) {  // d-th derivative of sum p_i x^i
      ld s = 0;
      for (std::size_t i = static_cast<std::size_t>(d); i < p.size(); ++i) {
        ld f = 1;
        for (int q = 0; q < d; ++q) f *= static_cast<ld>(i) - q;
        s += p[i] * f * std::pow(x, static_cast<ld>(i) - d);
      }
      return s;
    };
    // homogeneous part e^{-sigma t}(a cos + b sin) with value x0 and rate v0 at t = 0
    auto homogeneous = [&](ld x0, ld v0, ld tt, int d) {
      const ld a = x0, b = (v0 + sigma() * a) / wd();
      const ld e = std::exp(-sigma() * tt), co = std::cos(wd() * tt), si = std::sin(wd() * tt);
      if (d == 0) return e * (a * co + b * si);
      return e * ((-sigma() * a + wd() * b) * co + (-sigma() * b - wd() * a) * si);
    };
    const auto p = particular(u);
    const ld x0 = -eval(p, 0, 0), v0 = -eval(p, 0, 1);
    if (t <= duration) return eval(p, t, 0) + homogeneous(x0, v0, t, 0);
    const ld xt = eval(p, duration, 0) + homogeneous(x0, v0, duration, 0);
    const ld vt = eval(p, duration, 1) + homogeneous(x0, v0, duration, 1);
    return amplitude / k + homogeneous(xt - amplitude / k, vt, t - duration, 0);
  }
};

template <class Scalar>
void check_oscillator(Scalar tolerance) {
  // k = 4, J = 2 (omega_n = sqrt 2) and zeta = 1e-3: the lightly damped case over 100 periods
  const Scalar k = 4, j = 2, c = Scalar(2e-3) * std::sqrt(k * j);
  const Oscillator truth{k, c, j};
  const auto plant = oscillator<Scalar>(k, c, j);
  PoleExpansionOptions<Scalar> options;
  options.count = 2;
  const auto expansion = pole_expansion(plant, options);
  INFO(expansion.message);
  REQUIRE(expansion.status == Status::converged);
  REQUIRE(expansion.certified);
  CHECK(expansion.poles_used == 2);
  const Scalar horizon = Scalar(100) * Scalar(2) * Scalar(kPiL) / Scalar(truth.wd());
  std::vector<Scalar> t;
  for (int i = 0; i <= 4000; ++i) t.push_back(horizon * Scalar(i) / Scalar(4000));
  const auto step = time_response(expansion, step_input<Scalar>(0), t);
  const auto impulse = time_response(expansion, impulse_input<Scalar>(0), t);
  const auto smooth = time_response(expansion, smooth_step_input<Scalar>(0, Scalar(1), Scalar(3)), t);
  std::vector<Scalar> s, h, hr, q;
  for (const Scalar x : t) {
    s.push_back(static_cast<Scalar>(truth.step(x)));
    h.push_back(static_cast<Scalar>(truth.impulse(x)));
    hr.push_back(static_cast<Scalar>(truth.impulse_rate(x)));
    q.push_back(static_cast<Scalar>(truth.smooth_step(x, 1, 3)));
  }
  // the responses are of size 1/k = 0.25 (step) and 1/(J omega) = 0.35 (impulse); the tolerance
  // is relative to those: the root and the residues are exact to a few eps, and the phase error
  // of e^{lambda t} grows like eps |lambda| t (t |lambda| ~ 630 at 100 periods)
  CHECK(max_abs_difference(step.outputs, 0, s) <= tolerance);
  CHECK(max_abs_difference(step.outputs, 1, h) <= tolerance);  // the rate of a step is the impulse response
  CHECK(max_abs_difference(impulse.outputs, 0, h) <= tolerance);
  CHECK(max_abs_difference(impulse.outputs, 1, hr) <= tolerance);
  CHECK(max_abs_difference(smooth.outputs, 0, q) <= tolerance);
  // released from the static deflection under u = 0.5: (0.5 / k) - 0.5 x the step's closed form
  const auto release = release_response(expansion, 0, Scalar(0.5), t);
  std::vector<Scalar> free_vibration;
  for (const Scalar x : t) free_vibration.push_back(static_cast<Scalar>(ld(0.5) / truth.k - ld(0.5) * truth.step(x)));
  CHECK(max_abs_difference(release.outputs, 0, free_vibration) <= tolerance);
  CHECK(std::abs(static_gain(expansion)(0, 0).real() - 1 / k) <= tolerance);
  // two poles are all of G: the remainder and hence the estimate vanish to rounding
  CHECK(step.error_estimate(0) <= tolerance);
  CHECK(smooth.error_estimate(0) <= tolerance);
  std::printf("time_response oscillator (%s): step %.2e, impulse %.2e, rate %.2e, smooth %.2e over 100 periods\n",
              sizeof(Scalar) == sizeof(double) ? "double" : "long double",
              static_cast<double>(max_abs_difference(step.outputs, 0, s)),
              static_cast<double>(max_abs_difference(impulse.outputs, 0, h)),
              static_cast<double>(max_abs_difference(impulse.outputs, 1, hr)),
              static_cast<double>(max_abs_difference(smooth.outputs, 0, q)));
}

// --- the cantilever, L = EI = mu = 1 -----------------------------------------------------------

/// beta_k of cos b cosh b = -1, written cos b + 1/cosh b = 0 (no overflow), by Newton.
ld cantilever_beta(int k) {
  ld b = (k - ld(0.5)) * kPiL;
  for (int i = 0; i < 60; ++i) {
    const ld f = std::cos(b) + 1 / std::cosh(b), fp = -std::sin(b) - std::tanh(b) / std::cosh(b);
    const ld d = f / fp;
    b -= d;
    if (std::abs(d) < 1e-18L * b) break;
  }
  return b;
}

/// The clamped-free mode cosh bx - cos bx - s (sinh bx - sin bx), s = (cosh b + cos b) /
/// (sinh b + sin b), normalised to int_0^1 phi^2 = 1, with the exponentially large parts
/// combined (cosh bx - s sinh bx = [e^{bx} (1 - s) + e^{-bx} (1 + s)] / 2).
ld cantilever_mode(int k, ld x) {
  const ld b = cantilever_beta(k);
  const ld denominator = 1 - std::exp(-2 * b) + 2 * std::sin(b) * std::exp(-b);  // 2 (sinh b + sin b) e^{-b}
  const ld one_minus_s = 2 * (std::sin(b) - std::cos(b) - std::exp(-b)) * std::exp(-b) / denominator;
  const ld s = 1 - one_minus_s;
  const ld grow = (std::sin(b) - std::cos(b) - std::exp(-b)) * 2 * std::exp(b * (x - 1)) / denominator;
  return (grow + std::exp(-b * x) * (1 + s)) / 2 - std::cos(b * x) + s * std::sin(b * x);
}

/// q'' + w^2 q = u(t) from rest, u the quintic move of height 1 over [0, T] then 1: the
/// polynomial particular solution q_p = sum_i (-1)^i u^{(2i)} / w^{2i+2} plus cos / sin.
ld undamped_smooth_step(ld w, ld t, ld duration) {
  auto u_derivative = [&](ld x, int d) {  // d-th derivative of 10 y^3 - 15 y^4 + 6 y^5, y = x / T
    const ld y = x / duration;
    const ld coeffs[6] = {0, 0, 0, 10, -15, 6};
    ld sum = 0;
    for (int i = d; i < 6; ++i) {
      ld f = 1;
      for (int q = 0; q < d; ++q) f *= i - q;
      sum += coeffs[i] * f * std::pow(y, static_cast<ld>(i - d));
    }
    return sum / std::pow(duration, static_cast<ld>(d));
  };
  auto qp = [&](ld x, int d) {  // d = 0: q_p, d = 1: q_p'
    ld sum = 0, w2 = w * w, power = 1 / w2;
    for (int i = 0; 2 * i + d <= 5; ++i) {
      sum += (i % 2 == 0 ? 1 : -1) * u_derivative(x, 2 * i + d) * power;
      power /= w2;
    }
    return sum;
  };
  auto on_first = [&](ld x, int d) {
    const ld a = -qp(0, 0), b = -qp(0, 1) / w;
    return qp(x, d) + (d == 0 ? a * std::cos(w * x) + b * std::sin(w * x) : -a * w * std::sin(w * x) + b * w * std::cos(w * x));
  };
  if (t <= duration) return on_first(t, 0);
  const ld x0 = on_first(duration, 0) - 1 / (w * w), v0 = on_first(duration, 1);
  return 1 / (w * w) + x0 * std::cos(w * (t - duration)) + v0 / w * std::sin(w * (t - duration));
}

Plant cantilever_plant() {
  return Plant(Chain({Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free),
               {{SensorKind::deflection, 0, 1.0, "tip"}, {SensorKind::deflection, 0, 0.5, "middle"}},
               {{ActuatorKind::point_force, 0, 1.0, "tip force"}});
}

// --- the FE reference -------------------------------------------------------------------------

/// The FE model's outputs (joint angle, joint rate, tip deflection) for a two-piece input (a
/// polynomial from 0, another from `switch_time`), integrated exactly: the FE model in the
/// energy coordinates [Omega eta; eta'] of its undamped modes (K phi = w^2 M phi), extended by the
/// input's Taylor vector (u, u', ..., u^(5)), whose derivative is a shift, so that one matrix
/// exponential exp(h F) propagates both over a step without error. All in long double (the FE
/// matrices have condition ~(elements)^4: double would cost the low modes 1e-7).
/// The joint's direction b (theta = b^T q, generalised torque b tau) and the tip's c (w = c^T q)
/// are the rank-one changes of K under +1 of kp and under a unit ground spring at the tip; their
/// signs cancel in theta / tau, and the relative sign of c is that of w_tip = -L2 theta at rest
/// (psi = -dw/dz, types.hpp).
Eigen::MatrixXd fe_response(const Chain& closed_double, int elements, const std::vector<double>& first, double switch_time,
                            const std::vector<double>& second, double step, int steps) {
  using Mat = Eigen::Matrix<ld, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec = Eigen::Matrix<ld, Eigen::Dynamic, 1>;
  const auto closed = flexarm::testing::chain_cast<ld>(closed_double);
  const auto joint = closed.joint(1);
  auto tip_spring = closed.elements();
  tip_spring.push_back(BasicTranslationalSpring<ld>{1, 0});
  const auto fe = flexarm_test::assemble_fe(closed, elements);
  const auto fe_kp = flexarm_test::assemble_fe(closed.with_joint_gains(1, joint.position_gain + 1, joint.velocity_gain), elements);
  const auto fe_spring = flexarm_test::assemble_fe(BasicChain<ld>(tip_spring, closed.left(), closed.right()), elements);
  auto rank_one = [](const Mat& d) {
    Eigen::Index i = 0;
    d.diagonal().maxCoeff(&i);
    return Vec(d.col(i) / std::sqrt(d(i, i)));
  };
  const Vec b = rank_one(fe_kp.K - fe.K);
  Vec c = rank_one(fe_spring.K - fe.K);
  if (c.dot(fe.K.ldlt().solve(b)) > 0) c = -c;
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat> modes(fe.K, fe.M);
  const Mat phi = modes.eigenvectors();
  const Vec w = modes.eigenvalues().cwiseSqrt();
  const int n = static_cast<int>(w.size()), taylor = 6;
  const Vec pb = phi.transpose() * b;
  Mat f = Mat::Zero(2 * n + taylor, 2 * n + taylor);
  f.block(0, n, n, n) = w.asDiagonal();
  f.block(n, 0, n, n) = -Mat(w.asDiagonal());
  f.block(n, n, n, n) = -phi.transpose() * fe.C * phi;
  f.block(n, 2 * n, n, 1) = pb;
  for (int k = 0; k + 1 < taylor; ++k) f(2 * n + k, 2 * n + k + 1) = 1;
  const Mat propagator = (f * static_cast<ld>(step)).exp();
  const Vec angle = (pb.array() / w.array()).matrix(), tip = ((phi.transpose() * c).array() / w.array()).matrix();
  Vec x = Vec::Zero(2 * n + taylor);
  for (std::size_t k = 0; k < first.size(); ++k) x(2 * n + static_cast<int>(k)) = first[k];
  const long switch_step = std::lround(switch_time / step);
  Eigen::MatrixXd out(3, steps + 1);
  for (int s = 0; s <= steps; ++s) {
    if (s == switch_step) {
      x.tail(taylor).setZero();
      for (std::size_t k = 0; k < second.size(); ++k) x(2 * n + static_cast<int>(k)) = second[k];
    }
    out(0, s) = static_cast<double>(angle.dot(x.head(n)));
    out(1, s) = static_cast<double>(pb.dot(x.segment(n, n)));
    out(2, s) = static_cast<double>(tip.dot(x.head(n)));
    x = propagator * x;
  }
  return out;
}

Plant paper_plant_with_tip(const Chain& closed) {
  return Plant(closed,
               {{SensorKind::joint_angle, 1, 0.0, "angle"}, {SensorKind::joint_rate, 1, 0.0, "rate"},
                {SensorKind::deflection, 2, 0.5, "tip"}},
               {{ActuatorKind::joint_torque, 1, 0.0, "torque"}});
}

}  // namespace

TEST_CASE("time response: phi_k(z) against its integral by Gauss quadrature", "[time_response]") {
  // phi_k(z) = 1/(k-1)! int_0^1 e^{(1-x) z} x^{k-1} dx, by the composite 8-point Gauss rule on 50
  // panels in long double (|z| h <= 1 on every panel: exact to ~1e-18 relative): checks the series, the upward
  // recurrence and the switch between them at |z| = k + 1, for growing and decaying z alike
  const ld nodes[4] = {0.1834346424956498049L, 0.5255324099163289858L, 0.7966664774136267396L, 0.9602898564975362317L};
  const ld gauss[4] = {0.3626837833783619830L, 0.3137066458778872873L, 0.2223810344533744706L, 0.1012285362903762591L};
  double worst = 0;
  for (int k = 1; k <= 9; ++k)
    for (double r : {1e-3, 0.9, 1.0, 2.0, 3.0, 5.0, 8.0, 9.9, 10.0, 10.1, 20.0, 50.0})
      for (int a = 0; a <= 12; ++a) {
        const complex z = std::polar(r, a * 3.14159265358979323846 / 12);
        std::complex<ld> quadrature = 0;
        for (int panel = 0; panel < 50; ++panel)
          for (int g = 0; g < 4; ++g)
            for (int sign : {-1, 1}) {
              const ld x = (panel + ld(0.5) + sign * nodes[g] / 2) / 50;
              quadrature += gauss[g] / 100 * std::exp((1 - x) * std::complex<ld>(z)) * std::pow(x, static_cast<ld>(k - 1));
            }
        for (int i = 2; i < k; ++i) quadrature /= static_cast<ld>(i);
        const complex value = detail::phi<double>(k, z);
        worst = std::max(worst, static_cast<double>(std::abs(std::complex<ld>(value) - quadrature) / std::abs(quadrature)));
      }
  // measured 1.4e-15 (the series loses at most a few digits just below |z| = k + 1)
  CHECK(worst <= 8e-15);
}

TEST_CASE("time response: a single oscillator against its closed forms over 100 periods", "[time_response]") {
  check_oscillator<double>(1e-12);
  // long double: the same with 2^11 times smaller rounding
  check_oscillator<long double>(1e-15L);
}

TEST_CASE("time response: a rigid body on a damper (a simple pole at s = 0) against the closed form", "[time_response]") {
  // J theta'' + c theta' = tau: G = 1 / (s (J s + c)); step t/c - J/c^2 (1 - e^{-ct/J}),
  // impulse (1 - e^{-ct/J}) / c, ramp t^2 / (2c) - J t / c^2 + J^2 / c^3 (1 - e^{-ct/J})
  const double j = 2, c = 0.1;
  const auto plant = oscillator<double>(0, c, j);
  PoleExpansionOptions<double> options;
  options.count = 2;
  const auto expansion = pole_expansion(plant, options);
  INFO(expansion.message);
  REQUIRE(expansion.status == Status::converged);
  REQUIRE(expansion.terms.size() == 2);
  CHECK(expansion.terms.front().pole == complex(0));
  const auto t = grid(200, 400);
  const auto step = time_response(expansion, step_input(0, 1.0), t);
  const auto impulse = time_response(expansion, impulse_input(0, 1.0), t);
  const auto ramp = time_response(expansion, ramp_input(0, 1.0), t);
  std::vector<double> s, h, r;
  for (double x : t) {
    const double decay = 1 - std::exp(-c * x / j);
    s.push_back(x / c - j / (c * c) * decay);
    h.push_back(decay / c);
    r.push_back(x * x / (2 * c) - j * x / (c * c) + j * j / (c * c * c) * decay);
  }
  // the responses grow to 2e3 (step) and 2e5 (ramp) at t = 200: a relative 1e-13 of those
  CHECK(max_abs_difference(step.outputs, 0, s) <= 1e-13 * 2e3);
  CHECK(max_abs_difference(impulse.outputs, 0, h) <= 1e-13 * 10);
  CHECK(max_abs_difference(ramp.outputs, 0, r) <= 1e-13 * 2e5);
}

TEST_CASE("time response: the cantilever against the closed-form modal sum, and the remainder's gain", "[time_response]") {
  const Plant plant = cantilever_plant();
  const double duration = 1.0;  // the quintic move, a little over half the first period 1.79
  const auto t = grid(20, 500);
  // the truth: 400 modes by the closed forms plus the exact static value for the rest
  // (x^2 (3 - x) / 6 for a unit tip force: 1/3 at the tip, 5/48 at the middle); the modes left
  // out then follow u quasi-statically to within sum 4 / w^4 |u''| < 1e-21
  const int truth_modes = 400;
  const ld statics[2] = {1.0L / 3, 5.0L / 48};
  const ld where[2] = {1.0L, 0.5L};
  std::vector<std::vector<ld>> modal(2, std::vector<ld>(t.size(), 0));
  std::vector<ld> tail = {statics[0], statics[1]};
  std::vector<std::vector<std::vector<ld>>> per_mode(2);  // per sensor, per mode: response over t
  std::vector<ld> frequencies;
  for (int k = 1; k <= truth_modes; ++k) {
    const ld w = std::pow(cantilever_beta(k), 2), tip = cantilever_mode(k, 1);
    frequencies.push_back(w);
    for (int i = 0; i < 2; ++i) {
      const ld gain = cantilever_mode(k, where[i]) * tip;
      tail[static_cast<std::size_t>(i)] -= gain / (w * w);
      std::vector<ld> y;
      for (double x : t) y.push_back(gain * undamped_smooth_step(w, x, duration));
      per_mode[static_cast<std::size_t>(i)].push_back(y);
    }
  }
  auto truth = [&](int i) {
    std::vector<double> y(t.size());
    for (std::size_t q = 0; q < t.size(); ++q) {
      ld sum = tail[static_cast<std::size_t>(i)] * (t[q] >= duration ? 1 : std::pow(t[q] / duration, 3) * (10 - 15 * t[q] / duration + 6 * std::pow(t[q] / duration, 2)));
      for (int k = 0; k < truth_modes; ++k) sum += per_mode[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)][q];
      y[q] = static_cast<double>(sum);
    }
    return y;
  };
  auto plain = [&](int i, int modes) {  // the truncated modal sum: the first `modes` modes, nothing else
    std::vector<double> y(t.size(), 0);
    for (std::size_t q = 0; q < t.size(); ++q)
      for (int k = 0; k < modes; ++k) y[q] += static_cast<double>(per_mode[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)][q]);
    return y;
  };
  const std::vector<double> truth_tip = truth(0), truth_middle = truth(1);
  // the truth's tip is +-2 and static 1/3 (identities of the normalised closed form)
  CHECK(std::abs(std::abs(cantilever_mode(7, 1)) - 2) < 1e-15L);

  double previous = 1;
  for (int n : {4, 8, 16, 32}) {
    PoleExpansionOptions<double> options;
    options.count = n;
    const auto expansion = pole_expansion(plant, options);
    INFO("N = " << n << ": " << expansion.message);
    REQUIRE(expansion.status == Status::converged);
    // poles and residues against w_k = beta_k^2 and phi_k(a) phi_k(1) / (2 j w_k): relative
    // 1e-12 (Muller to rounding, the contour to 0.4^48 ~ 1e-19 relative)
    ld static_sum[2] = {0, 0};
    for (std::size_t k = 0; k < expansion.terms.size(); ++k) {
      const auto& term = expansion.terms[k];
      const int mode = static_cast<int>(k) + 1;
      const ld w = std::pow(cantilever_beta(mode), 2);
      CHECK(std::abs(term.pole - complex(0, static_cast<double>(w))) <= 1e-12 * static_cast<double>(w));
      for (int i = 0; i < 2; ++i) {
        const ld gain = cantilever_mode(mode, where[i]) * cantilever_mode(mode, 1);
        const complex residue(0, static_cast<double>(-gain / (2 * w)));
        // relative to the tip's residue 2 / w (the middle's vanishes near nodes of the mode)
        CHECK(std::abs(term.laurent[0](i, 0) - residue) <= 1e-12 * 2 / static_cast<double>(w));
        static_sum[i] += gain / (w * w);
      }
    }
    // e_0 = G(0) - G_N(0) against the closed-form static value minus the closed-form modes:
    // absolute 1e-15 (rounding of G(0) ~ 1/3)
    for (int i = 0; i < 2; ++i)
      CHECK(std::abs(expansion.remainder[0](i, 0).real() - static_cast<double>(statics[i] - static_sum[i])) <= 1e-15);

    const auto smooth = time_response(expansion, smooth_step_input(0, 1.0, duration), t);
    const double ours = max_abs_difference(smooth.outputs, 0, truth_tip);
    const double ours_middle = max_abs_difference(smooth.outputs, 1, truth_middle);
    const auto plain_tip = plain(0, n / 2);
    double plain_truth = 0;
    for (std::size_t q = 0; q < t.size(); ++q) plain_truth = std::max(plain_truth, std::abs(plain_tip[q] - truth_tip[q]));
    std::printf("time_response cantilever N = %2d: smooth move, tip error %.2e (estimate %.2e), middle %.2e; plain modal sum %.2e; remainder %.2e\n",
                n, ours, smooth.error_estimate(0), ours_middle, plain_truth, smooth.remainder_size(0));
    // the remainder's gain: the plain sum leaves out sum 4 / w^2 u(t) ~ N^-3, ours only the
    // ringing of the jumps in u''' (~ 60 / T^3 sum 4 / w^4, ~N^-7) and rounding; at least
    // 100 times better from N = 8 on, and the errors fall by more than 8 (N^-3) per doubling
    // until rounding (1e-15 of the response ~0.33)
    if (n >= 8) CHECK(ours * 100 <= plain_truth);
    CHECK((ours <= previous / 8 || ours <= 1e-14));
    // the estimate (the ringing of the first omitted terms) is of the size of the error and
    // above it here (measured: the error is 0.5 to 0.85 of it above rounding), and not far above
    // it, down to the estimate's own rounding floor. The e_j are contour means of
    // E = G - (the N principal parts) on |s| = rho, so each carries a rounding of a few eps of
    // S = |e_0| + sum |c_k| / (|lambda_k| - rho) (the terms subtracted) over rho^j; 16 eps S
    // leaves room for G's evaluation and the subtraction. The estimate weighs e_n .. e_{n+1}
    // by the jumps of the quintic move's 3rd, 4th and 5th derivatives at both ends (60, 360,
    // 720 for T = 1) and e_3 by the largest 3rd derivative, 60: at N = 32 that floor is about
    // 1e-12 (the estimate 2.3e-13, the error 2.4e-14); at N <= 16 the truncation is far above it.
    double terms_sum = std::abs(expansion.remainder[0](0, 0));
    const double rho = expansion.remainder_radius;
    for (const auto& term : expansion.terms)
      terms_sum += (term.pair ? 2 : 1) * std::abs(term.laurent[0](0, 0)) / (std::abs(term.pole) - rho);
    const double jumps[3] = {60, 360, 720};  // 3rd, 4th, 5th derivative of the move at its ends
    double weight = 60 / std::pow(rho, 3);
    for (int j = 0; j < 3; ++j) weight += 2 * jumps[j] / std::pow(rho, j + 4);
    const double estimate_floor = 16 * std::numeric_limits<double>::epsilon() * terms_sum * weight;
    INFO("the estimate's rounding floor " << estimate_floor);
    CHECK(ours <= smooth.error_estimate(0) + 1e-14);
    CHECK(smooth.error_estimate(0) <= 4 * ours + estimate_floor);
    previous = ours;

    // a step: the omitted modes ring with sum 4/w^2 cos(w t) (all in phase at t = 0), so the
    // error is exactly e_0 at its largest, which the estimate says: within 1 % and rounding
    const auto step = time_response(expansion, step_input(0, 1.0), t);
    std::vector<double> step_truth(t.size());
    for (std::size_t q = 0; q < t.size(); ++q) {
      ld sum = statics[0];
      for (int k = 1; k <= truth_modes; ++k) {
        const ld w = frequencies[static_cast<std::size_t>(k - 1)];
        sum -= 4 / (w * w) * std::cos(w * t[q]);
      }
      step_truth[q] = static_cast<double>(sum);
    }
    const double step_error = max_abs_difference(step.outputs, 0, step_truth);
    std::printf("time_response cantilever N = %2d: step, tip error %.2e (estimate %.2e)\n", n, step_error, step.error_estimate(0));
    CHECK(std::abs(step_error - step.error_estimate(0)) <= 0.01 * step.error_estimate(0) + 1e-13);
  }
}

TEST_CASE("time response: a free joint on a beam (a double pole at s = 0) against the closed form", "[time_response]") {
  // a pinned-free beam L = EI = mu = 1 driven by a torque at the pin through a free joint:
  // G = 3 / s^2 (rigid rotation, J = mu L^3 / 3) + sum phi_k'(0)^2 / (N_k (s^2 + w_k^2)),
  // phi_k = sin bx + (sin b / sinh b) sinh bx, tan b = tanh b, N_k = int phi_k^2
  const Plant plant(Chain({RotaryJoint{0.0, 0.0, 0.0, 0.0, true}, Beam{1.0, 1.0, 1.0}}, Boundary::clamped, Boundary::free),
                    {{SensorKind::joint_angle, 0, 0.0, "angle"}}, {{ActuatorKind::joint_torque, 0, 0.0, "torque"}});
  PoleExpansionOptions<double> options;
  options.count = 12;
  const auto expansion = pole_expansion(plant, options);
  INFO(expansion.message);
  REQUIRE(expansion.status == Status::converged);
  REQUIRE(expansion.terms.front().pole == complex(0));
  REQUIRE(expansion.terms.front().multiplicity == 2);
  // c_{-2} = 1 / J = 3 and c_{-1} = 0 (no damping): to 1e-12 (the contour around 0 at rounding)
  CHECK(std::abs(expansion.terms.front().laurent[1](0, 0) - complex(3)) <= 1e-12 * 3);
  CHECK(std::abs(expansion.terms.front().laurent[0](0, 0)) <= 1e-12 * 3);
  std::vector<ld> weights, frequencies;
  for (std::size_t k = 1; k < expansion.terms.size(); ++k) {
    ld b = (static_cast<ld>(k) + ld(0.25)) * kPiL;  // tan b = tanh b, near (k + 1/4) pi
    for (int it = 0; it < 50; ++it) b -= (std::sin(b) * std::cosh(b) - std::cos(b) * std::sinh(b)) / (2 * std::sin(b) * std::sinh(b));
    const ld ratio = std::sin(b) / std::sinh(b);
    ld norm = 0;  // int_0^1 phi^2 by the composite 8-point Gauss rule on 64 panels (exact to rounding here)
    const ld nodes[4] = {0.1834346424956498049L, 0.5255324099163289858L, 0.7966664774136267396L, 0.9602898564975362317L};
    const ld gauss[4] = {0.3626837833783619830L, 0.3137066458778872873L, 0.2223810344533744706L, 0.1012285362903762591L};
    for (int panel = 0; panel < 64; ++panel)
      for (int g = 0; g < 4; ++g)
        for (int sign : {-1, 1}) {
          const ld x = (panel + ld(0.5) + sign * nodes[g] / 2) / 64;
          const ld v = std::sin(b * x) + ratio * std::sinh(b * x);
          norm += gauss[g] / 128 * v * v;
        }
    const ld slope = b * (1 + ratio), w = b * b;
    const complex residue(0, static_cast<double>(-slope * slope / (norm * 2 * w)));
    const auto& term = expansion.terms[k];
    CHECK(std::abs(term.pole - complex(0, static_cast<double>(w))) <= 1e-12 * static_cast<double>(w));
    CHECK(std::abs(term.laurent[0](0, 0) - residue) <= 1e-11 * std::abs(residue));
    weights.push_back(slope * slope / norm);
    frequencies.push_back(w);
  }
  // the step: 3 t^2 / 2 + e_0 + sum_k g_k / w_k^2 (1 - cos w_k t) with the same N modes; the
  // expansion's e_0 agrees with the closed-form modes' sum up to the truncation, so only the
  // rigid-body drift and the modes are compared (relative 1e-12 of the drift ~1.5e2 at t = 10)
  const auto t = grid(10, 200);
  const auto step = time_response(expansion, step_input(0, 1.0), t);
  const double e0 = expansion.remainder[0](0, 0).real();
  std::vector<double> truth;
  for (double x : t) {
    ld y = ld(1.5) * x * x + e0;
    for (std::size_t k = 0; k < weights.size(); ++k) {
      const ld w = frequencies[k];
      y += weights[k] / (w * w) * (1 - std::cos(w * x));
    }
    truth.push_back(static_cast<double>(y));
  }
  CHECK(max_abs_difference(step.outputs, 0, truth) <= 1e-12 * 150);
}

TEST_CASE("time response: the paper's arm against an exact-exponential FE integration over 100 periods", "[time_response][paper]") {
  const auto gains = exact_joint_gains(flexarm::testing::paper_arm(), 1, {complex(-1.36, 1.36)});
  REQUIRE(gains.status == Status::converged);
  struct Case {
    const char* name;
    double kv_scale;  // of the designed kv: 1 (Table 4-2 case 2), 0.0017 (lowest mode at zeta 1.04e-3)
    double period;    // of the lowest mode
  };
  for (const Case& c : {Case{"case 2", 1.0, 2 * 3.14159265358979 / 1.36}, Case{"zeta 1e-3", 0.0017, 2 * 3.14159265358979 / 1.4562663}}) {
    const Chain closed =
        flexarm::testing::paper_arm().with_joint_gains(1, gains.position_gain, gains.velocity_gain * c.kv_scale);
    const Plant plant = paper_plant_with_tip(closed);
    PoleExpansionOptions<double> options;
    options.count = 40;
    const auto expansion = pole_expansion(plant, options);
    INFO(c.name << ": " << expansion.message);
    REQUIRE(expansion.status == Status::converged);
    if (c.kv_scale != 1.0) {  // the lowest mode really is lightly damped
      const auto lowest = expansion.terms.front().pole;
      CHECK(-lowest.real() / std::abs(lowest) == Approx(1.04e-3).epsilon(0.02));
    }
    // the static value of a torque step is exactly 1 / (k + kp) (the outboard beam unloaded):
    // G_N(0) + e_0, to rounding
    double static_value = expansion.remainder[0](0, 0).real();
    for (const auto& term : expansion.terms) static_value -= (term.pair ? 2 : 1) * (term.laurent[0](0, 0) / term.pole).real();
    CHECK(std::abs(static_value - 1 / (1e-6 + gains.position_gain)) <= 1e-12 / gains.position_gain);
    CHECK(std::abs(static_gain(expansion)(0, 0).real() - static_value) <= 1e-15 * static_value);

    // a smooth command of the joint angle, r the quintic move over 2 s, through the loop:
    // u = kp r + kv r'
    const double duration = 2, step = 0.25;
    const int steps = static_cast<int>(std::ceil(105 * c.period / step));
    const auto command = joint_command_input(plant, 0, 1.0, duration);
    std::vector<double> t;
    for (int s = 0; s <= steps; ++s) t.push_back(s * step);
    const auto y = time_response(expansion, command, t);
    const Eigen::MatrixXd coarse = fe_response(closed, 12, command.pieces[0].taylor, duration, command.pieces[1].taylor, step, steps);
    const Eigen::MatrixXd fine = fe_response(closed, 24, command.pieces[0].taylor, duration, command.pieces[1].taylor, step, steps);
    // Richardson: the Hermite FE model's error is O(h^4) (its header), so (16 fine - coarse) / 15
    // removes it and leaves O(h^6)
    const Eigen::MatrixXd extrapolated = (16 * fine - coarse) / 15;
    const char* names[3] = {"angle", "rate", "tip"};
    for (int i = 0; i < 3; ++i) {
      const double fe_change = (fine.row(i) - coarse.row(i)).cwiseAbs().maxCoeff();
      const double error_fine = (fine.row(i) - y.outputs.row(i)).cwiseAbs().maxCoeff();
      const double error_extrapolated = (extrapolated.row(i) - y.outputs.row(i)).cwiseAbs().maxCoeff();
      std::printf("time_response paper arm %s, %s over %d periods: |FE24 - exact| %.2e (FE12 - FE24: %.2e), |Richardson - exact| %.2e, estimate %.2e\n",
                  c.name, names[i], static_cast<int>(steps * step / c.period), error_fine, fe_change, error_extrapolated,
                  y.error_estimate(i));
      // the fine mesh's error is the FE's: (FE12 - FE24) / 15 at order 4, within a factor 2
      CHECK(error_fine <= 2 * fe_change / 15 + 2 * y.error_estimate(i));
      // the target, 1e-8 against the (extrapolated) reference over 100 periods
      CHECK(error_extrapolated <= 1e-8);
    }
    if (c.kv_scale != 1.0) continue;
    // a torque step excites every mode: the N = 40 poles leave the ringing of the rest (e_0 at
    // t = 0, 3.6e-5 for the angle) and the FE model's high modes are wrong; the FE's change from
    // 12 to 24 elements bounds its error (it converges at least 4 times per halving here)
    const auto torque_step = time_response(expansion, step_input(0, 1.0), t);
    const Eigen::MatrixXd step_coarse = fe_response(closed, 12, {1.0}, duration, {1.0}, step, steps);
    const Eigen::MatrixXd step_fine = fe_response(closed, 24, {1.0}, duration, {1.0}, step, steps);
    for (int i : {0, 2}) {  // the rate's step (the angle's impulse response) is not resolved at t = 0+
      const double fe_change = (step_fine.row(i) - step_coarse.row(i)).cwiseAbs().maxCoeff();
      const double error_fine = (step_fine.row(i) - torque_step.outputs.row(i)).cwiseAbs().maxCoeff();
      std::printf("time_response paper arm case 2, torque step, %s: |FE24 - exact| %.2e (FE12 - FE24: %.2e), estimate %.2e\n",
                  names[i], error_fine, fe_change, torque_step.error_estimate(i));
      CHECK(error_fine <= 1.5 * torque_step.error_estimate(i) + fe_change);
    }
  }
}

TEST_CASE("time response: bad input is refused naming the field", "[time_response]") {
  const auto plant = oscillator<double>(4, 0.1, 2);
  PoleExpansionOptions<double> options;
  options.count = 2;
  const auto expansion = pole_expansion(plant, options);
  REQUIRE(expansion.status == Status::converged);
  auto message = [&](const std::vector<double>& t, const InputSignal& u) {
    try {
      time_response(expansion, u, t);
    } catch (const flexarm::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(message({0.0, -1.0}, step_input(0, 1.0)), Catch::StartsWith("times/1"));
  CHECK_THAT(message({std::nan("")}, step_input(0, 1.0)), Catch::StartsWith("times/0"));
  CHECK_THAT(message({HUGE_VAL}, step_input(0, 1.0)), Catch::StartsWith("times/0"));
  CHECK_THAT(message({1.0}, step_input(1, 1.0)), Catch::StartsWith("actuator"));
  CHECK_THAT(message({1.0}, InputSignal{0, {}}), Catch::StartsWith("pieces"));
  CHECK_THAT(message({1.0}, InputSignal{0, {{1.0, {1.0}, 0.0}, {0.5, {0.0}, 0.0}}}), Catch::StartsWith("pieces/1/start"));
  CHECK_THAT(message({1.0}, InputSignal{0, {{0.0, std::vector<double>(10, 1.0), 0.0}}}), Catch::StartsWith("pieces/0/taylor"));
  CHECK_THAT(message({1.0}, InputSignal{0, {{0.0, {std::nan("")}, 0.0}}}), Catch::StartsWith("pieces/0/taylor/0"));
  CHECK_THROWS_WITH(smooth_step_input(0, 1.0, 0.0), Catch::StartsWith("duration"));
  CHECK_THROWS_WITH(smooth_step_input(0, 1.0, std::nan("")), Catch::StartsWith("duration"));
  CHECK_THROWS_WITH(joint_command_input(plant, 0, 1.0, -1.0), Catch::StartsWith("duration"));
  const Plant no_sensor(plant.chain(), {}, plant.actuators());
  const Plant no_actuator(plant.chain(), plant.sensors(), {});
  CHECK_THROWS_WITH(pole_expansion(no_sensor, options), Catch::StartsWith("sensors"));
  CHECK_THROWS_WITH(pole_expansion(no_actuator, options), Catch::StartsWith("actuators"));
  PoleExpansionOptions<double> bad = options;
  bad.count = 0;
  CHECK_THROWS_WITH(pole_expansion(plant, bad), Catch::StartsWith("count"));
  bad = options;
  bad.remainder_order = 9;
  CHECK_THROWS_WITH(pole_expansion(plant, bad), Catch::StartsWith("remainder_order"));
  bad = options;
  bad.samples = 3;
  CHECK_THROWS_WITH(pole_expansion(plant, bad), Catch::StartsWith("samples"));
  // a failed expansion (the contour search cannot certify a chain whose only roots are at
  // s = 0; the default, the Wittrick-Williams count, certifies this conservative one, so the
  // contour is forced) is reported, and a response from it refused
  PoleExpansionOptions<double> contour = options;
  contour.search.certificate = Certificate::argument_principle;
  const auto free_body = pole_expansion(oscillator<double>(0, 0, 2), contour);
  CHECK(free_body.status == Status::failed);
  CHECK_THROWS_WITH(time_response(free_body, step_input(0, 1.0), {1.0}), Catch::StartsWith("expansion"));
  // a rigid-body plant has no static equilibrium to release from
  const auto damped_body = pole_expansion(oscillator<double>(0, 0.1, 2), options);
  REQUIRE(damped_body.status == Status::converged);
  CHECK_THROWS_WITH(release_response(damped_body, 0, 1.0, {1.0}), Catch::StartsWith("expansion"));
}
