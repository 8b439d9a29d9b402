// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of elements/*.hpp: the six element types, their transfer matrices T(s).
#include "bindings.hpp"
#include "flexarm/elements/element.hpp"

namespace flexarm::python {
namespace {

constexpr const char* transfer_matrix_doc = R"doc(
Transfer matrix T(s) of the element: ``x_right = T(s) @ x_left`` (sec. 3.2).

Parameters
----------
s : complex
    Laplace variable (1/time).

Returns
-------
numpy.ndarray
    4 x 4 complex, acting on the state ``[-w, psi, M, V]`` (length, rad, force*length, force).
)doc";

constexpr const char* validate_doc = R"doc(
Checks the parameters (finite, and positive or non-negative as required).

Parameters
----------
field : str
    Name of the element in the message, e.g. ``"/chain/0"``.

Raises
------
ValueError
    Naming the offending parameter, e.g. ``/chain/0/EI: must be positive``.
)doc";

std::string fields(std::initializer_list<std::pair<const char*, double>> values) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ", ") + std::string(v.first) + "=" + repr_double(v.second);
  return out;
}

}  // namespace

void bind_elements(py::module_& m) {
  using py::arg;

  py::class_<Beam>(m, "Beam", R"doc(
A uniform Bernoulli-Euler beam, modelled exactly (no discretisation; sec. 3.2).

Parameters
----------
length : float
    L (length).
EI : float
    Bending stiffness (force * length^2).
mu : float
    Mass per unit length (mass / length).
damping_time : float
    Kelvin-Voigt (strain-rate) damping time c (time), default 0 (undamped): the bending moment
    is ``EI (w'' + c dw''/dt)``, so a mode of frequency omega gets a damping ratio of about
    ``c omega / 2``. Eigenvalues are then counted only in ``|s| < 1 / (2 c)``.
)doc")
      .def(py::init([](double length, double EI, double mu, double damping_time) {
             Beam b{length, EI, mu};
             b.damping_time = damping_time;
             return b;
           }),
           arg("length"), arg("EI"), arg("mu"), arg("damping_time") = 0.0)
      .def_readwrite("length", &Beam::length, "L (length)")
      .def_readwrite("EI", &Beam::EI, "bending stiffness (force * length^2)")
      .def_readwrite("mu", &Beam::mu, "mass per unit length (mass / length)")
      .def_readwrite("damping_time", &Beam::damping_time,
                     "Kelvin-Voigt damping time c (time): EI becomes EI (1 + c s); 0 is undamped")
      .def("beta", &Beam::beta, arg("s"), R"doc(
The dimensionless beam frequency beta, ``beta^4 = -s^2 L^4 mu / (EI (1 + c s))`` (sec. 3.2, c = damping_time).

Parameters
----------
s : complex
    Laplace variable (1/time).

Returns
-------
complex
    beta (dimensionless); undamped, real and positive on the positive imaginary axis.
)doc")
      .def("beta_of", &Beam::beta_of, arg("s"), arg("x"), R"doc(
beta of a piece of this beam.

Parameters
----------
s : complex
    Laplace variable (1/time).
x : float
    Length of the piece (length).

Returns
-------
complex
    ``x (mu/EI)^(1/4) sqrt(-i s) / (1 + c s)^(1/4)`` (dimensionless).
)doc")
      .def("wavenumber_scale", &Beam::wavenumber_scale, R"doc(
``(mu/EI)^(1/4)``, so that ``beta = L (mu/EI)^(1/4) sqrt(-i s)``.

Returns
-------
float
    (time^(1/2) / length).
)doc")
      .def("transfer_matrix", &Beam::transfer_matrix, arg("s"), transfer_matrix_doc)
      .def("piece_transfer_matrix", &Beam::piece_transfer_matrix, arg("s"), arg("x"), R"doc(
Transfer matrix of a piece of this beam of length x.

Parameters
----------
s : complex
    Laplace variable (1/time).
x : float
    Length of the piece (length).

Returns
-------
numpy.ndarray
    4 x 4 complex, acting on ``[-w, psi, M, V]``.
)doc")
      .def("validate", &Beam::validate, arg("field") = "beam", validate_doc)
      .def("__eq__", [](const Beam& a, const Beam& b) { return a.length == b.length && a.EI == b.EI && a.mu == b.mu && a.damping_time == b.damping_time; }, py::is_operator())
      .def("__repr__",
           [](const Beam& b) {
             std::string f = fields({{"length", b.length}, {"EI", b.EI}, {"mu", b.mu}});
             if (b.damping_time != 0) f += ", " + fields({{"damping_time", b.damping_time}});
             return "Beam(" + f + ")";
           });

  py::class_<RotaryJoint>(m, "RotaryJoint", R"doc(
A massless rotary joint: torsional spring, damper, torque actuator and joint feedback.

Its moment balance is ``k_eff(s) theta = M + tau`` with
``k_eff(s) = (stiffness + position_gain) + (damping + velocity_gain) s``; the feedback
``u = -(kp theta + kv dtheta/dt)`` acts as an added spring kp and damper kv.

Parameters
----------
stiffness : float
    k (torque / rad), >= 0.
damping : float
    c (torque / (rad/time)), >= 0.
position_gain : float
    kp of the joint feedback (torque / rad).
velocity_gain : float
    kv of the joint feedback (torque / (rad/time)).
actuated : bool
    Whether a torque actuator acts across the joint.
)doc")
      .def(py::init([](double stiffness, double damping, double position_gain, double velocity_gain, bool actuated) {
             return RotaryJoint{stiffness, damping, position_gain, velocity_gain, actuated};
           }),
           arg("stiffness") = 0.0, arg("damping") = 0.0, arg("position_gain") = 0.0, arg("velocity_gain") = 0.0,
           arg("actuated") = false)
      .def_readwrite("stiffness", &RotaryJoint::stiffness, "k (torque / rad)")
      .def_readwrite("damping", &RotaryJoint::damping, "c (torque / (rad/time))")
      .def_readwrite("position_gain", &RotaryJoint::position_gain, "kp (torque / rad)")
      .def_readwrite("velocity_gain", &RotaryJoint::velocity_gain, "kv (torque / (rad/time))")
      .def_readwrite("actuated", &RotaryJoint::actuated, "whether a torque actuator acts across the joint")
      .def("effective_stiffness", &RotaryJoint::effective_stiffness, arg("s"), R"doc(
``k_eff(s) = (k + kp) + (c + kv) s``.

Parameters
----------
s : complex
    Laplace variable (1/time).

Returns
-------
complex
    Dynamic stiffness of the joint (torque / rad).
)doc")
      .def("transfer_matrix", &RotaryJoint::transfer_matrix, arg("s"),
           "Transfer matrix ``I + E_(psi,M) / k_eff(s)`` (singular for a free joint).\n\n"
           "Parameters\n----------\ns : complex\n    Laplace variable (1/time).\n\n"
           "Returns\n-------\nnumpy.ndarray\n    4 x 4 complex, acting on ``[-w, psi, M, V]``.")
      .def("validate", &RotaryJoint::validate, arg("field") = "joint", validate_doc)
      .def("__eq__",
           [](const RotaryJoint& a, const RotaryJoint& b) {
             return a.stiffness == b.stiffness && a.damping == b.damping && a.position_gain == b.position_gain &&
                    a.velocity_gain == b.velocity_gain && a.actuated == b.actuated;
           }, py::is_operator())
      .def("__repr__", [](const RotaryJoint& j) {
        return "RotaryJoint(" +
               fields({{"stiffness", j.stiffness},
                       {"damping", j.damping},
                       {"position_gain", j.position_gain},
                       {"velocity_gain", j.velocity_gain}}) +
               ", actuated=" + (j.actuated ? "True" : "False") + ")";
      });

  py::class_<PointMass>(m, "PointMass", R"doc(
A point mass with rotary inertia at a station: V jumps by ``m s^2 w`` and M by ``J s^2 psi``.

Parameters
----------
mass : float
    m (mass), >= 0.
inertia : float
    J, rotary inertia about the station (mass * length^2), >= 0.
)doc")
      .def(py::init([](double mass, double inertia) { return PointMass{mass, inertia}; }), arg("mass") = 0.0,
           arg("inertia") = 0.0)
      .def_readwrite("mass", &PointMass::mass, "m (mass)")
      .def_readwrite("inertia", &PointMass::inertia, "J about the station (mass * length^2)")
      .def("transfer_matrix", &PointMass::transfer_matrix, arg("s"), transfer_matrix_doc)
      .def("validate", &PointMass::validate, arg("field") = "mass", validate_doc)
      .def("__eq__", [](const PointMass& a, const PointMass& b) { return a.mass == b.mass && a.inertia == b.inertia; }, py::is_operator())
      .def("__repr__",
           [](const PointMass& p) { return "PointMass(" + fields({{"mass", p.mass}, {"inertia", p.inertia}}) + ")"; });

  py::class_<TranslationalSpring>(m, "TranslationalSpring", R"doc(
A translational spring and damper from a station to the ground: V jumps by ``(k + c s) w``.

Parameters
----------
stiffness : float
    k (force / length), >= 0.
damping : float
    c (force / (length/time)), >= 0.
)doc")
      .def(py::init([](double stiffness, double damping) { return TranslationalSpring{stiffness, damping}; }),
           arg("stiffness") = 0.0, arg("damping") = 0.0)
      .def_readwrite("stiffness", &TranslationalSpring::stiffness, "k (force / length)")
      .def_readwrite("damping", &TranslationalSpring::damping, "c (force / (length/time))")
      .def("transfer_matrix", &TranslationalSpring::transfer_matrix, arg("s"), transfer_matrix_doc)
      .def("validate", &TranslationalSpring::validate, arg("field") = "spring", validate_doc)
      .def("__eq__",
           [](const TranslationalSpring& a, const TranslationalSpring& b) {
             return a.stiffness == b.stiffness && a.damping == b.damping;
           }, py::is_operator())
      .def("__repr__", [](const TranslationalSpring& t) {
        return "TranslationalSpring(" + fields({{"stiffness", t.stiffness}, {"damping", t.damping}}) + ")";
      });

  py::class_<RigidLink>(m, "RigidLink", R"doc(
A massless rigid link: -w grows by ``length * psi`` and M by ``length * V``.

Parameters
----------
length : float
    l (length), > 0.
)doc")
      .def(py::init([](double length) { return RigidLink{length}; }), arg("length"))
      .def_readwrite("length", &RigidLink::length, "l (length)")
      .def("transfer_matrix", &RigidLink::transfer_matrix, arg("s"), transfer_matrix_doc)
      .def_static("matrix", &RigidLink::matrix, arg("l"),
                  "Transfer matrix of a rigid link (independent of s).\n\n"
                  "Parameters\n----------\nl : float\n    Length (length).\n\n"
                  "Returns\n-------\nnumpy.ndarray\n    4 x 4 complex.")
      .def("validate", &RigidLink::validate, arg("field") = "link", validate_doc)
      .def("__eq__", [](const RigidLink& a, const RigidLink& b) { return a.length == b.length; }, py::is_operator())
      .def("__repr__", [](const RigidLink& l) { return "RigidLink(" + fields({{"length", l.length}}) + ")"; });

  py::class_<RigidBody>(m, "RigidBody", R"doc(
A rigid body between two attachment points: ``T = Link(l - e) PointMass(m, J) Link(e)``.

Parameters
----------
mass : float
    m (mass), >= 0.
inertia : float
    J about the centre of mass (mass * length^2), >= 0.
length : float
    Distance between the attachment points (length), >= 0.
center_offset : float
    e, from the left attachment point to the centre of mass (length), in [0, length].
)doc")
      .def(py::init([](double mass, double inertia, double length, double center_offset) {
             return RigidBody{mass, inertia, length, center_offset};
           }),
           arg("mass") = 0.0, arg("inertia") = 0.0, arg("length") = 0.0, arg("center_offset") = 0.0)
      .def_readwrite("mass", &RigidBody::mass, "m (mass)")
      .def_readwrite("inertia", &RigidBody::inertia, "J about the centre of mass (mass * length^2)")
      .def_readwrite("length", &RigidBody::length, "distance between the attachment points (length)")
      .def_readwrite("center_offset", &RigidBody::center_offset, "left attachment point to centre of mass (length)")
      .def("transfer_matrix", &RigidBody::transfer_matrix, arg("s"), transfer_matrix_doc)
      .def("validate", &RigidBody::validate, arg("field") = "rigid_body", validate_doc)
      .def("__eq__",
           [](const RigidBody& a, const RigidBody& b) {
             return a.mass == b.mass && a.inertia == b.inertia && a.length == b.length && a.center_offset == b.center_offset;
           }, py::is_operator())
      .def("__repr__", [](const RigidBody& r) {
        return "RigidBody(" +
               fields({{"mass", r.mass}, {"inertia", r.inertia}, {"length", r.length}, {"center_offset", r.center_offset}}) +
               ")";
      });

  m.def("transfer_matrix", [](const Element& e, complex s) { return transfer_matrix(e, s); }, arg("element"), arg("s"),
        R"doc(
Transfer matrix T(s) of any element (sec. 3.2).

Parameters
----------
element : Beam | RotaryJoint | PointMass | TranslationalSpring | RigidLink | RigidBody
    The element.
s : complex
    Laplace variable (1/time).

Returns
-------
numpy.ndarray
    4 x 4 complex, ``x_right = T(s) @ x_left`` on ``[-w, psi, M, V]``.
)doc");
  m.def("element_type_name", [](const Element& e) { return std::string(element_type_name(e)); }, arg("element"),
        R"doc(
The element's name as used in specs.

Parameters
----------
element : Beam | RotaryJoint | PointMass | TranslationalSpring | RigidLink | RigidBody
    The element.

Returns
-------
str
    "beam", "joint", "mass", "spring", "link" or "rigid_body".
)doc");
  m.def("element_length", [](const Element& e) { return element_length(e); }, arg("element"), R"doc(
Length along the arm covered by the element.

Parameters
----------
element : Beam | RotaryJoint | PointMass | TranslationalSpring | RigidLink | RigidBody
    The element.

Returns
-------
float
    Length (length); 0 for lumped elements.
)doc");
}

}  // namespace flexarm::python
