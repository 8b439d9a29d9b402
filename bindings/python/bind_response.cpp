// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of response/ports.hpp and response/transfer_function.hpp: sensors,
/// actuators and the exact G(s), vectorised over an array of s with the GIL released.
#include "bindings.hpp"
#include "flexarm/response/ports.hpp"
#include "flexarm/response/transfer_function.hpp"

namespace flexarm::python {
namespace {

SensorKind sensor_kind(const std::string& name) {
  return enum_from_name<SensorKind>(name,
                                    {{"joint_angle", SensorKind::joint_angle},
                                     {"joint_rate", SensorKind::joint_rate},
                                     {"deflection", SensorKind::deflection},
                                     {"slope", SensorKind::slope}},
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
      .def(py::init(&sensor_kind), arg("name"),
           "SensorKind from its name.\n\nParameters\n----------\nname : str\n"
           "    \"joint_angle\", \"joint_rate\", \"deflection\" or \"slope\".");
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

  m.def(
      "transfer_function",
      [](const Chain& chain, const std::vector<Sensor>& sensors, const std::vector<Actuator>& actuators,
         const py::object& s) {
        const int p = static_cast<int>(sensors.size()), n_in = static_cast<int>(actuators.size());
        return evaluate_over(s, p, n_in, [&](const complex& z) { return transfer_function(chain, sensors, actuators, z); });
      },
      arg("chain"), arg("sensors"), arg("actuators"), arg("s"), R"doc(
The exact transfer function G(s) from actuators to sensors (sec. 3.3.4).

Solved from the boundary-value problem of the whole chain at each s (not a modal sum).
Vectorised: one call evaluates every element of an array of s, with the GIL released.

Parameters
----------
chain : Chain
    The arm.
sensors : list of Sensor
    p outputs (rad, rad/time, length or rad by kind).
actuators : list of Actuator
    m inputs (torque or force by kind).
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
    of G) to rounding: the message names that s.
)doc");
}

}  // namespace flexarm::python
