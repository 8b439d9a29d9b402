// SPDX-License-Identifier: MIT
/// \file
/// \brief The plant: a chain with its sensors and actuators, validated once (the model).
///
/// The algorithms above the chain (mode_outputs, transfer_function, build_modal_model, design)
/// take a plant, as pinocchio's algorithms take a model: an immutable description checked when
/// it is built, so that nothing re-validates inside a loop. What is computed at one s (the
/// block system and its factorisation) is data, built per call from the plant.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flexarm/chain/chain.hpp"
#include "flexarm/detail/block_system.hpp"
#include "flexarm/errors.hpp"
#include "flexarm/plant/compensator.hpp"
#include "flexarm/plant/ports.hpp"

namespace flexarm {

template <class Scalar>
class BasicPlant {
 public:
  using chain_type = BasicChain<Scalar>;
  using sensor_type = BasicSensor<Scalar>;
  using actuator_type = BasicActuator<Scalar>;

  /// Validates every sensor and actuator against the chain; throws invalid_argument naming
  /// the first that does not fit, as `<prefix>sensors/<i>/...` or `<prefix>actuators/<k>/...`
  /// (a spec passes prefix "/" so that the names are JSON pointers).
  /// \param chain the arm (lengths, stiffnesses and masses in one consistent set of units)
  /// \param sensors the outputs y, in order (may be empty: an arm to analyse only); each reads a
  ///   joint angle (rad) or rate (rad/time), or a deflection (length) or slope (rad) at a point
  /// \param actuators the inputs u, in order (may be empty): joint torques (force x length) or
  ///   point forces (force)
  /// \param prefix put before every field name in a message ("/" for a spec: JSON pointers)
  /// \return (constructor) the validated, immutable plant
  /// \throws invalid_argument naming the first sensor or actuator that does not fit the chain
  /// \code
  /// const Plant plant(arm, {{SensorKind::joint_angle, 1}, {SensorKind::joint_rate, 1}},
  ///                   {{ActuatorKind::joint_torque, 1}});
  /// \endcode
  explicit BasicPlant(chain_type chain, std::vector<sensor_type> sensors = {}, std::vector<actuator_type> actuators = {},
                      const std::string& prefix = "")
      : chain_(std::move(chain)), sensors_(std::move(sensors)), actuators_(std::move(actuators)) {
    for (std::size_t i = 0; i < sensors_.size(); ++i) validate(sensors_[i], chain_, prefix + "sensors/" + std::to_string(i));
    for (std::size_t k = 0; k < actuators_.size(); ++k)
      validate(actuators_[k], chain_, prefix + "actuators/" + std::to_string(k));
    for (const auto& x : sensors_)
      if (!is_joint_sensor(x.kind)) points_.push_back({x.element, x.position});
    for (const auto& a : actuators_)
      if (a.kind == ActuatorKind::point_force) loads_.push_back({a.element, a.position});
  }

  const chain_type& chain() const { return chain_; }
  const std::vector<sensor_type>& sensors() const { return sensors_; }
  const std::vector<actuator_type>& actuators() const { return actuators_; }
  /// p, the number of outputs.
  int outputs() const { return static_cast<int>(sensors_.size()); }
  /// m, the number of inputs.
  int inputs() const { return static_cast<int>(actuators_.size()); }

  /// The same plant with the feedback gains of joint `index` replaced. The geometry and the
  /// joints' actuation are unchanged, so the ports stay valid and are not checked again.
  BasicPlant with_joint_gains(std::size_t index, Scalar kp, Scalar kv) const {
    BasicPlant p = *this;
    p.chain_ = chain_.with_joint_gains(index, kp, kv);
    return p;
  }

  /// m x p real gains K.
  using GainMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// \brief The plant with the static output feedback u = -K y + v closed around it.
  ///
  /// The result is again a plant with the same ports: its inputs are now v, and its transfer
  /// function, mode shapes and eigenvalues are those of the closed loop. Entries that feed a joint
  /// torque its own joint's angle or rate fold into that joint's position and velocity gains (the
  /// chain's fast characteristic keeps working, as with with_joint_gains); every other entry is
  /// kept as output_feedback() and enters the exact model as the bordered block system
  /// A(s) + B K C(s) (plant/plant_characteristic.hpp). Adding to a plant that already has
  /// feedback adds the gains.
  /// \param gains K, inputs() x outputs(), finite (units of actuator k per unit of sensor i)
  /// \throws invalid_argument if K has the wrong shape or a non-finite entry
  BasicPlant with_output_feedback(const GainMatrix& gains) const {
    FLEXARM_CHECK(gains.rows() == inputs() && gains.cols() == outputs(), "gains",
                  "K must be actuators x sensors (" << inputs() << " x " << outputs() << "), got " << gains.rows() << " x "
                                                    << gains.cols());
    BasicPlant p = *this;
    if (p.feedback_.size() == 0) p.feedback_ = GainMatrix::Zero(inputs(), outputs());
    for (int a = 0; a < inputs(); ++a)
      for (int i = 0; i < outputs(); ++i) {
        const Scalar k = gains(a, i);
        FLEXARM_CHECK(detail::is_finite(k), "gains", "K(" << a << ", " << i << ") is not finite");
        if (k == Scalar(0)) continue;
        const auto& act = actuators_[static_cast<std::size_t>(a)];
        const auto& sen = sensors_[static_cast<std::size_t>(i)];
        if (act.kind == ActuatorKind::joint_torque && is_joint_sensor(sen.kind) && sen.element == act.element) {
          const auto& j = p.chain_.joint(act.element);
          p.chain_ = sen.kind == SensorKind::joint_angle ? p.chain_.with_joint_gains(act.element, j.position_gain + k, j.velocity_gain)
                                                         : p.chain_.with_joint_gains(act.element, j.position_gain, j.velocity_gain + k);
        } else {
          p.feedback_(a, i) += k;
        }
      }
    if (p.feedback_.isZero(Scalar(0))) p.feedback_.resize(0, 0);
    return p;
  }

  /// \brief The plant with a dynamic compensator closed around it: x_c' = A x_c + B y,
  /// u = -C x_c + v (plant/compensator.hpp).
  ///
  /// As with_output_feedback, the result is a plant with the same ports (inputs v) whose
  /// transfer function, mode shapes and eigenvalues are those of the closed loop; its eigenvalues
  /// are those of the plant and the compensator together (q more). Static output feedback, before
  /// or after, adds to it.
  /// \param compensator A (q x q), B (q x p), C (m x q), finite
  /// \throws invalid_argument if the shapes do not fit the plant, an entry is not finite
  ///   ("compensator/A", ...) or the plant already has a compensator ("compensator")
  BasicPlant with_compensator(BasicCompensator<Scalar> compensator) const {
    FLEXARM_CHECK(!compensator_, "compensator", "the plant already has a compensator closed around it");
    compensator.validate(inputs(), outputs(), "compensator");
    BasicPlant p = *this;
    p.compensator_ = std::move(compensator);
    return p;
  }

  /// The gains of with_output_feedback that do not fold into a joint (inputs() x outputs()), or
  /// an empty matrix when there are none.
  const GainMatrix& output_feedback() const { return feedback_; }
  /// The compensator of with_compensator, if any.
  const std::optional<BasicCompensator<Scalar>>& compensator() const { return compensator_; }
  /// Whether some feedback acts beyond the chain's joints: static gains that do not fold into a
  /// joint (output_feedback() is not empty) or a compensator. Then the closed loop is the bordered
  /// block system, not the chain alone.
  bool has_output_feedback() const { return feedback_.size() > 0 || compensator_.has_value(); }

  /// The points of the chain where deflection and slope sensors read the state.
  const std::vector<detail::ChainPoint<Scalar>>& measurement_points() const { return points_; }
  /// The points where point forces act.
  const std::vector<detail::ChainPoint<Scalar>>& load_points() const { return loads_; }

 private:
  chain_type chain_;
  std::vector<sensor_type> sensors_;
  std::vector<actuator_type> actuators_;
  std::vector<detail::ChainPoint<Scalar>> points_, loads_;
  GainMatrix feedback_;  // m x p, or empty
  std::optional<BasicCompensator<Scalar>> compensator_;
};

using Plant = BasicPlant<double>;

namespace detail {

/// The right-hand side of a unit input of actuator `a`.
template <class Scalar>
typename BlockSystem<Scalar>::Vector input(const BlockSystem<Scalar>& sys, const BasicActuator<Scalar>& a) {
  return a.kind == ActuatorKind::joint_torque ? sys.joint_torque_input(a.element)
                                              : sys.point_force_input(a.element, a.position);
}

/// Sensor `sensor` reads coefficient x x(unknown) of a solution x: (unknown, coefficient).
template <class Scalar>
std::pair<int, Complex<Scalar>> output_entry(const BlockSystem<Scalar>& sys, const BasicSensor<Scalar>& sensor) {
  using C = Complex<Scalar>;
  const auto at = [&](int component) { return 4 * sys.node_at(sensor.element, sensor.position) + component; };
  switch (sensor.kind) {
    case SensorKind::joint_angle: return {sys.joint_unknown(sensor.element), C(1)};
    case SensorKind::joint_rate: return {sys.joint_unknown(sensor.element), sys.s()};
    case SensorKind::deflection: return {at(kMinusW), C(-1)};  // w = -(-w)
    case SensorKind::slope: return {at(kPsi), C(1)};
    case SensorKind::deflection_rate: return {at(kMinusW), -sys.s()};
    case SensorKind::slope_rate: return {at(kPsi), sys.s()};
    case SensorKind::moment: return {at(kMoment), C(1)};
    case SensorKind::shear: return {at(kShear), C(1)};
  }
  return {0, C(0)};
}

/// The reading of sensor `sensor` in a solution x of the block system.
template <class Scalar>
Complex<Scalar> output(const BlockSystem<Scalar>& sys, const BasicSensor<Scalar>& sensor,
                       const typename BlockSystem<Scalar>::Vector& x) {
  const auto [unknown, coefficient] = output_entry(sys, sensor);
  return coefficient * x(unknown);
}

/// The feedback around the plant at s (feedback_gain).
template <class Scalar>
struct FeedbackAt {
  /// u = -H(s) y, m x p: the static gains that do not fold into a joint plus the compensator's
  /// C (sI - A)^{-1} B; empty when the plant has no feedback beyond its joints
  ComplexMatrix<Scalar> gain;
  Complex<Scalar> compensator_determinant{1};  ///< det(sI - A) of the compensator (1 without one)
  /// sI - A is exactly singular: `gain` holds the static gains only
  bool compensator_singular = false;
};

/// The feedback around the plant at s as one complex m x p gain H(s), with the compensator's
/// determinant (FeedbackAt).
template <class Scalar>
FeedbackAt<Scalar> feedback_gain(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s) {
  using C = Complex<Scalar>;
  FeedbackAt<Scalar> out;
  if (!plant.has_output_feedback()) return out;
  out.gain = ComplexMatrix<Scalar>::Zero(plant.inputs(), plant.outputs());
  if (plant.output_feedback().size() > 0) out.gain += plant.output_feedback().template cast<C>();
  if (const auto& c = plant.compensator()) {
    const auto at = c->evaluate(s);
    out.compensator_determinant = at.determinant;
    out.compensator_singular = at.singular;
    if (!at.singular) out.gain += at.gain;
  }
  return out;
}

/// The block system of the plant's chain at s, cut at every measurement point and load. With
/// feedback beyond the joints (BasicPlant::has_output_feedback) the loads are always there and
/// A(s) carries B H(s) C(s): the equations of u = -H(s) y (feedback_gain). `gain`, when given,
/// is H(s) already evaluated.
template <class Scalar>
BlockSystem<Scalar> block_system(const BasicPlant<Scalar>& plant, const Complex<Scalar>& s, bool with_loads = true,
                                 const ComplexMatrix<Scalar>* gain = nullptr) {
  BlockSystem<Scalar> sys(plant.chain(), s, plant.measurement_points(),
                          with_loads || plant.has_output_feedback() ? plant.load_points() : std::vector<ChainPoint<Scalar>>{});
  if (!plant.has_output_feedback()) return sys;
  using Piece = typename BlockSystem<Scalar>::Piece;
  const ComplexMatrix<Scalar> k = gain ? *gain : feedback_gain(plant, s).gain;
  for (int a = 0; a < plant.inputs(); ++a) {
    const auto& act = plant.actuators()[static_cast<std::size_t>(a)];
    const auto [row, b] = sys.input_entry(act.kind == ActuatorKind::joint_torque ? Piece::joint : Piece::load, act.element,
                                          act.position);
    for (int i = 0; i < plant.outputs(); ++i) {
      if (k(a, i) == Complex<Scalar>(0)) continue;
      const auto [column, c] = output_entry(sys, plant.sensors()[static_cast<std::size_t>(i)]);
      sys.add_coupling(row, column, b * k(a, i) * c);  // A x - B u = 0 with u = -H C x
    }
  }
  return sys;
}

}  // namespace detail

}  // namespace flexarm
