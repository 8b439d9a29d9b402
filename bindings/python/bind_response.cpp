// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of response/ports.hpp and response/transfer_function.hpp: sensors,
/// actuators and the exact G(s), vectorised over an array of s with the GIL released.
#include "bindings.hpp"

#include <optional>

#include "flexarm/plant/plant.hpp"
#include "flexarm/plant/plant_characteristic.hpp"
#include "flexarm/plant/ports.hpp"
#include "flexarm/response/transfer_function.hpp"

namespace flexarm::python {
namespace {

SensorKind sensor_kind(const std::string& name) {
  return enum_from_name<SensorKind>(name,
                                    {{"joint_angle", SensorKind::joint_angle},
                                     {"joint_rate", SensorKind::joint_rate},
                                     {"deflection", SensorKind::deflection},
                                     {"slope", SensorKind::slope},
                                     {"deflection_rate", SensorKind::deflection_rate},
                                     {"slope_rate", SensorKind::slope_rate},
                                     {"moment", SensorKind::moment},
                                     {"shear", SensorKind::shear}},
                                    "kind", "sensor kind");
}

ActuatorKind actuator_kind(const std::string& name) {
  return enum_from_name<ActuatorKind>(
      name, {{"joint_torque", ActuatorKind::joint_torque}, {"point_force", ActuatorKind::point_force}}, "kind",
      "actuator kind");
}

std::string port_repr(const char* type, const char* kind, std::size_t element, double position, const std::string& name) {
  std::string out = std::string(type) + "(\"" + kind + "\", element=" + std::to_string(element);
  if (position != 0) out += ", position=" + repr_double(position);
  if (!name.empty()) out += ", name=" + py::repr(py::str(name)).cast<std::string>();
  return out + ")";
}

}  // namespace

void bind_response(py::module_& m) {
  using py::arg;

  py::enum_<SensorKind>(m, "SensorKind",
                        "What a sensor measures. Wherever a SensorKind is expected its name may be passed.")
      .value("joint_angle", SensorKind::joint_angle, "theta = psi_right - psi_left of a rotary joint (rad)")
      .value("joint_rate", SensorKind::joint_rate, "s theta (rad/time)")
      .value("deflection", SensorKind::deflection, "w at a point (length); w, not the state's -w")
      .value("slope", SensorKind::slope, "the state psi = -dw/dz at a point (rad)")
      .value("deflection_rate", SensorKind::deflection_rate, "s w at a point (length/time)")
      .value("slope_rate", SensorKind::slope_rate, "s psi at a point (rad/time)")
      .value("moment", SensorKind::moment, "the bending moment M at a point (force x length): a strain gauge")
      .value("shear", SensorKind::shear, "the shear force V at a point (force)")
      .def(py::init(&sensor_kind), arg("name"),
           "SensorKind from its name.\n\nParameters\n----------\nname : str\n"
           "    \"joint_angle\", \"joint_rate\", \"deflection\", \"slope\", \"deflection_rate\",\n"
           "    \"slope_rate\", \"moment\" or \"shear\".");
  set_str(m.attr("SensorKind"), [](SensorKind k) { return std::string(to_string(k)); });
  py::implicitly_convertible<py::str, SensorKind>();

  py::enum_<ActuatorKind>(m, "ActuatorKind",
                          "What an actuator applies. Wherever an ActuatorKind is expected its name may be passed.")
      .value("joint_torque", ActuatorKind::joint_torque,
             "torque across an actuated rotary joint, positive in the sense of theta (torque)")
      .value("point_force", ActuatorKind::point_force, "lateral force at a point, positive in the sense of w (force)")
      .def(py::init(&actuator_kind), arg("name"),
           "ActuatorKind from its name.\n\nParameters\n----------\nname : str\n    \"joint_torque\" or \"point_force\".");
  set_str(m.attr("ActuatorKind"), [](ActuatorKind k) { return std::string(to_string(k)); });
  py::implicitly_convertible<py::str, ActuatorKind>();

  py::class_<Sensor>(m, "Sensor", R"doc(
A sensor (an output of the plant).

Parameters
----------
kind : SensorKind or str
    "joint_angle" (rad), "joint_rate" (rad/time), "deflection" (length) or "slope" (rad).
element : int
    Index of the element it sits on (the joint for joint sensors).
position : float, optional
    Distance from that element's left end (length); 0 for joint sensors and lumped elements.
name : str, optional
    Free label.
)doc")
      .def(py::init([](SensorKind kind, std::size_t element, double position, std::string name) {
             return Sensor{kind, element, position, std::move(name)};
           }),
           arg("kind"), arg("element"), arg("position") = 0.0, arg("name") = "")
      // a name for the kind: unknown names raise ValueError (the implicit str -> SensorKind
      // conversion alone would turn them into a TypeError about the signature)
      .def(py::init([](const std::string& kind, std::size_t element, double position, std::string name) {
             return Sensor{sensor_kind(kind), element, position, std::move(name)};
           }),
           arg("kind"), arg("element"), arg("position") = 0.0, arg("name") = "")
      .def_readwrite("kind", &Sensor::kind, "SensorKind")
      .def_readwrite("element", &Sensor::element, "element index")
      .def_readwrite("position", &Sensor::position, "distance from the element's left end (length)")
      .def_readwrite("name", &Sensor::name, "free label")
      .def(
          "validate", [](const Sensor& s, const Chain& chain, const std::string& field) { validate(s, chain, field); },
          arg("chain"), arg("field") = "sensor", R"doc(
Checks that the sensor fits the chain.

Parameters
----------
chain : Chain
    The arm.
field : str, optional
    Name of the sensor in the message.

Raises
------
ValueError
    E.g. ``sensor/element: element 0 is not a joint``.
)doc")
      .def(
          "__eq__",
          [](const Sensor& a, const Sensor& b) {
            return a.kind == b.kind && a.element == b.element && a.position == b.position && a.name == b.name;
          },
          py::is_operator())
      .def("__repr__",
           [](const Sensor& s) { return port_repr("Sensor", to_string(s.kind), s.element, s.position, s.name); });

  py::class_<Actuator>(m, "Actuator", R"doc(
An actuator (an input of the plant).

Parameters
----------
kind : ActuatorKind or str
    "joint_torque" (torque, across an actuated joint) or "point_force" (force).
element : int
    Index of the element it acts on (the joint for a joint torque).
position : float, optional
    Distance from that element's left end (length) for a point force.
name : str, optional
    Free label.
)doc")
      .def(py::init([](ActuatorKind kind, std::size_t element, double position, std::string name) {
             return Actuator{kind, element, position, std::move(name)};
           }),
           arg("kind"), arg("element"), arg("position") = 0.0, arg("name") = "")
      // a name for the kind: unknown names raise ValueError (the implicit str -> ActuatorKind
      // conversion alone would turn them into a TypeError about the signature)
      .def(py::init([](const std::string& kind, std::size_t element, double position, std::string name) {
             return Actuator{actuator_kind(kind), element, position, std::move(name)};
           }),
           arg("kind"), arg("element"), arg("position") = 0.0, arg("name") = "")
      .def_readwrite("kind", &Actuator::kind, "ActuatorKind")
      .def_readwrite("element", &Actuator::element, "element index")
      .def_readwrite("position", &Actuator::position, "distance from the element's left end (length)")
      .def_readwrite("name", &Actuator::name, "free label")
      .def(
          "validate", [](const Actuator& a, const Chain& chain, const std::string& field) { validate(a, chain, field); },
          arg("chain"), arg("field") = "actuator", R"doc(
Checks that the actuator fits the chain.

Parameters
----------
chain : Chain
    The arm.
field : str, optional
    Name of the actuator in the message.

Raises
------
ValueError
    E.g. ``actuator/element: joint 1 is not actuated``.
)doc")
      .def(
          "__eq__",
          [](const Actuator& a, const Actuator& b) {
            return a.kind == b.kind && a.element == b.element && a.position == b.position && a.name == b.name;
          },
          py::is_operator())
      .def("__repr__",
           [](const Actuator& a) { return port_repr("Actuator", to_string(a.kind), a.element, a.position, a.name); });

  py::class_<Compensator>(m, "Compensator", R"doc(
A dynamic output-feedback compensator: x_c' = A x_c + B y, u = -C x_c.

An observer-based controller is one (``design`` with ``feedback="observer"`` returns it).
Closed around a plant with ``Plant.with_compensator``, its states join the closed loop.

Parameters
----------
A : numpy.ndarray
    q x q, the compensator's dynamics (1/time).
B : numpy.ndarray
    q x p, how the sensors drive its states.
C : numpy.ndarray
    m x q, u = -C x_c.
)doc")
      .def(py::init([](Eigen::MatrixXd a, Eigen::MatrixXd b, Eigen::MatrixXd c) {
             Compensator k;
             k.A = std::move(a);
             k.B = std::move(b);
             k.C = std::move(c);
             return k;
           }),
           arg("A"), arg("B"), arg("C"))
      .def_readonly("A", &Compensator::A, "q x q (1/time)")
      .def_readonly("B", &Compensator::B, "q x p")
      .def_readonly("C", &Compensator::C, "m x q")
      .def_property_readonly("states", &Compensator::states, "q")
      .def(
          "gain",
          [](const Compensator& k, complex s) {
            const auto at = k.evaluate(s);
            FLEXARM_CHECK(!at.singular, "s", "is an eigenvalue of the compensator's A: H(s) is infinite there");
            return ComplexMatrix<double>(at.gain);
          },
          arg("s"), R"doc(
H(s) = C (sI - A)^-1 B: the compensator as a transfer function, u = -H(s) y.

Parameters
----------
s : complex
    The Laplace variable (1/time), not an eigenvalue of A.

Returns
-------
numpy.ndarray
    m x p, complex.

Raises
------
ValueError
    If s is an eigenvalue of A (H is infinite there).
)doc")
      .def("__repr__", [](const Compensator& k) {
        return "Compensator(" + std::to_string(k.states()) + " states, " + std::to_string(k.B.cols()) + " sensors, " +
               std::to_string(k.C.rows()) + " actuators)";
      });

  py::class_<Plant>(m, "Plant", R"doc(
The plant: a chain with its sensors and actuators, validated once when it is made.

Every algorithm above the chain (`transfer_function`, `mode_outputs`, `build_modal_model`,
`design`) takes a plant; they also accept ``(chain, sensors, actuators)``, which builds one.

Parameters
----------
chain : Chain
    The arm.
sensors : list of Sensor, optional
    The outputs y, in order.
actuators : list of Actuator, optional
    The inputs u, in order.

Raises
------
ValueError
    Naming the first sensor or actuator that does not fit the chain, e.g.
    ``sensors/0/position: must not exceed the element's length 1``.
)doc")
      .def(py::init<Chain, std::vector<Sensor>, std::vector<Actuator>>(), arg("chain"),
           arg("sensors") = std::vector<Sensor>{}, arg("actuators") = std::vector<Actuator>{})
      .def_property_readonly("chain", &Plant::chain, "the Chain")
      .def_property_readonly("sensors", &Plant::sensors, "list of Sensor")
      .def_property_readonly("actuators", &Plant::actuators, "list of Actuator")
      .def("with_output_feedback", &Plant::with_output_feedback, arg("gains"), R"doc(
The plant with the static output feedback u = -K y + v closed around it.

Entries that feed a joint torque its own joint's angle or rate fold into that joint's gains;
the others enter the exact model as the bordered block system A(s) + B K C(s). The result is a
plant with the same ports (its inputs are now v); `transfer_function`, `find_eigenvalues`,
`build_modal_model` on it are those of the closed loop.

Parameters
----------
gains : numpy.ndarray
    K, actuators x sensors, real and finite (actuator units per sensor unit).

Returns
-------
Plant

Raises
------
ValueError
    If K has the wrong shape or a non-finite entry.
)doc")
      .def("with_compensator", &Plant::with_compensator, arg("compensator"), R"doc(
The plant with a dynamic compensator closed around it: x_c' = A x_c + B y, u = -C x_c + v.

The result has the same ports; its eigenvalues are those of the plant and the compensator
together (q more), from the bordered block system.

Parameters
----------
compensator : Compensator
    A (q x q), B (q x p), C (m x q), finite.

Returns
-------
Plant

Raises
------
ValueError
    If the shapes do not fit the plant (naming compensator/A, /B or /C), an entry is not
    finite, or the plant already has a compensator.
)doc")
      .def_property_readonly("compensator", &Plant::compensator, "the Compensator closed around the plant, or None")
      .def_property_readonly("output_feedback", &Plant::output_feedback,
                             "the feedback gains that did not fold into a joint (actuators x sensors; empty if none)")
      .def_property_readonly("has_output_feedback", &Plant::has_output_feedback,
                             "whether output feedback acts beyond the chain's joints")
      .def("with_joint_gains", &Plant::with_joint_gains, arg("index"), arg("position_gain"), arg("velocity_gain"), R"doc(
The same plant with the feedback gains of joint `index` replaced.

Parameters
----------
index : int
    Element index of a rotary joint.
position_gain, velocity_gain : float
    The joint's kp (torque/rad) and kv (torque time/rad).

Returns
-------
Plant
)doc")
      .def("__repr__", [](const Plant& p) {
        return "Plant(" + std::to_string(p.chain().size()) + " elements, " + std::to_string(p.outputs()) + " sensors, " +
               std::to_string(p.inputs()) + " actuators)";
      });

  static const char* const transfer_function_doc = R"doc(
The exact transfer function G(s) from actuators to sensors (sec. 3.3.4).

Solved from the boundary-value problem of the whole chain at each s (not a modal sum).
Vectorised: one call evaluates every element of an array of s, with the GIL released.

Parameters
----------
plant : Plant
    The arm with its p sensors and m actuators (or pass ``chain, sensors, actuators``).
s : complex or array_like of complex
    Laplace variable(s) (1/time); ``1j * omega`` for the frequency response at omega (rad/time).

Returns
-------
numpy.ndarray
    Complex, shape ``(p, m)`` for a scalar s, ``np.shape(s) + (p, m)`` for an array.
    Entry ``[..., i, k]`` is sensor i's response to a unit input of actuator k (units of
    sensor i per unit of actuator k).

Raises
------
ValueError
    If a sensor or actuator does not fit the chain, or if some s is an eigenvalue (a pole
    of G) to rounding (``PoleError``): the message names that s.
)doc";
  m.def(
      "transfer_function",
      [](const Plant& plant, const py::object& s) {
        return evaluate_over(s, plant.outputs(), plant.inputs(), [&](const complex& z) { return transfer_function(plant, z); });
      },
      arg("plant"), arg("s"), transfer_function_doc);
  m.def(
      "transfer_function",
      [](const Chain& chain, const std::vector<Sensor>& sensors, const std::vector<Actuator>& actuators,
         const py::object& s) {
        const Plant plant(chain, sensors, actuators);
        return evaluate_over(s, plant.outputs(), plant.inputs(), [&](const complex& z) { return transfer_function(plant, z); });
      },
      arg("chain"), arg("sensors"), arg("actuators"), arg("s"), transfer_function_doc);

  m.def(
      "find_eigenvalues",
      [](const Plant& plant, std::optional<RootSearchOptions<double>> options, std::optional<int> count) {
        RootSearchOptions<double> o = options.value_or(RootSearchOptions<double>{});
        if (count) o.count = *count;
        py::gil_scoped_release release;
        return find_eigenvalues(plant, o);
      },
      arg("plant"), arg("options") = py::none(), py::kw_only(), arg("count") = py::none(), R"doc(
The first N eigenvalues of a plant's closed loop by magnitude, certified by an argument-principle
count: with output feedback beyond the joints (``Plant.with_output_feedback``) the roots of the
bordered block determinant det(A(s) + B K C(s)), else those of the chain.

Parameters
----------
plant : Plant
    The plant with any feedback closed around it.
options : RootSearchOptions, optional
    Search options (default: N = 10).
count : int, optional
    N, overriding ``options.count``.

Returns
-------
RootSet
)doc");
}

}  // namespace flexarm::python
