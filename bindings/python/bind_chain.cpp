// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of chain/chain.hpp and chain/characteristic.hpp: Chain, P(s), det P_h(s).
#include "bindings.hpp"
#include "flexarm/chain/chain.hpp"
#include "flexarm/chain/characteristic.hpp"

namespace flexarm::python {

void bind_chain(py::module_& m) {
  using py::arg;

  py::class_<Chain>(m, "Chain", R"doc(
An immutable serial chain of elements between two boundary conditions.

Elements run from the left (inboard) end to the right (outboard) end; variations (new joint
gains, locked joints) are new chains.

Parameters
----------
elements : list of Beam | RotaryJoint | PointMass | TranslationalSpring | RigidLink | RigidBody
    At least one element, in order from the left end.
left, right : Boundary or str
    Boundary conditions at the left and right ends ("clamped", "pinned", "free", "sliding").
field : str, optional
    Name of the chain in error messages (default ``"/chain"``).

Raises
------
ValueError
    If the chain is empty or an element is invalid, e.g. ``/chain/2/EI: must be positive``.
)doc")
      .def(py::init<std::vector<Element>, Boundary, Boundary, const std::string&>(), arg("elements"), arg("left"),
           arg("right"), arg("field") = "/chain")
      // boundary names: an unknown name raises ValueError naming "left" or "right"
      .def(py::init([](std::vector<Element> elements, const std::string& left, const std::string& right,
                       const std::string& field) {
             return Chain(std::move(elements), boundary_from_string(left, "left"), boundary_from_string(right, "right"),
                          field);
           }),
           arg("elements"), arg("left"), arg("right"), arg("field") = "/chain")
      .def("elements", &Chain::elements, R"doc(
The elements, from the left end.

Returns
-------
list
    Copies of the elements (the chain itself is immutable).
)doc")
      .def("element", &Chain::element, arg("i"), R"doc(
Element i.

Parameters
----------
i : int
    Index from the left end (0-based).

Returns
-------
Beam | RotaryJoint | PointMass | TranslationalSpring | RigidLink | RigidBody
    A copy of the element.

Raises
------
IndexError
    If i is out of range.
)doc")
      .def("size", &Chain::size, "Number of elements.\n\nReturns\n-------\nint")
      .def("__len__", &Chain::size)
      .def("left", &Chain::left, "Boundary condition at the left (inboard) end.\n\nReturns\n-------\nBoundary")
      .def("right", &Chain::right, "Boundary condition at the right (outboard) end.\n\nReturns\n-------\nBoundary")
      .def("length", &Chain::length, R"doc(
Total length along the arm (beams, links and rigid bodies).

Returns
-------
float
    Length (length).
)doc")
      .def("joint", &Chain::joint, arg("index"), arg("field") = "joint", R"doc(
The rotary joint at element `index`.

Parameters
----------
index : int
    Element index of the joint.
field : str, optional
    Name used in the error message.

Returns
-------
RotaryJoint
    A copy of the joint.

Raises
------
ValueError
    If element `index` does not exist or is not a joint.
)doc")
      .def("with_joint_gains", &Chain::with_joint_gains, arg("index"), arg("kp"), arg("kv"), R"doc(
A copy of the chain with the feedback gains of joint `index` replaced.

Parameters
----------
index : int
    Element index of the joint.
kp : float
    Position gain (torque / rad).
kv : float
    Velocity gain (torque / (rad/time)).

Returns
-------
Chain
)doc")
      .def("with_joints_locked", &Chain::with_joints_locked, R"doc(
A copy with every rotary joint removed (locked): the clamped-actuator configuration.

Returns
-------
Chain
)doc")
      .def("__repr__", [](const Chain& c) {
        return "Chain(" + py::repr(py::cast(c.elements())).cast<std::string>() + ", left=\"" + to_string(c.left()) +
               "\", right=\"" + to_string(c.right()) + "\")";
      });

  py::class_<CharacteristicValue<double>>(m, "CharacteristicValue",
                                          "The characteristic function at one s, with how close s is to a root.")
      .def_readonly("value", &CharacteristicValue<double>::value,
                    "D(s) = det P_h(s) * prod_joints k_eff(s) as a ScaledComplex: zero exactly at the eigenvalues")
      .def_readonly("relative", &CharacteristicValue<double>::relative,
                    "|D(s)| / (sum of the magnitudes of D's terms as evaluated), in [0, 1]: a running error bound, "
                    "the same in any units (docs/residual.md); a few eps at a root")
      .def("__repr__", [](const CharacteristicValue<double>& v) {
        return "CharacteristicValue(value=" + py::repr(py::cast(v.value)).cast<std::string>() +
               ", relative=" + repr_double(v.relative) + ")";
      });

  m.def("characteristic", static_cast<CharacteristicValue<double> (*)(const Chain&, const complex&)>(&characteristic<double>), arg("chain"), arg("s"), R"doc(
The characteristic function D(s) = det P_h(s) * prod k_eff(s) (eqs. 7-8), in the stable
compound (Plucker-coordinate) form that keeps full precision at high frequency.

Parameters
----------
chain : Chain
    The arm.
s : complex
    Laplace variable (1/time).

Returns
-------
CharacteristicValue
    ``value`` (a ScaledComplex; its dimension depends on the chain) and ``relative``
    (|D| over the sum of its terms' magnitudes: a few eps at an eigenvalue, in any units).
)doc");
  m.def("chain_transfer_matrix", &chain_transfer_matrix<double>, arg("chain"), arg("s"), R"doc(
P(s) = T_n(s) ... T_1(s), the plain product: ``x_right = P(s) @ x_left``.

Loses the digits of det P_h to cancellation at high frequency (use `characteristic`).

Parameters
----------
chain : Chain
    The arm.
s : complex
    Laplace variable (1/time).

Returns
-------
numpy.ndarray
    4 x 4 complex on ``[-w, psi, M, V]``.
)doc");
  m.def("homogeneous_matrix", &homogeneous_matrix<double>, arg("chain"), arg("s"), R"doc(
P_h(s) of eq. (7): the rows of P that the right boundary sets to zero, the columns of the
states the left boundary leaves unknown.

Parameters
----------
chain : Chain
    The arm.
s : complex
    Laplace variable (1/time).

Returns
-------
numpy.ndarray
    2 x 2 complex.
)doc");
  m.def("plain_determinant", &plain_determinant<double>, arg("chain"), arg("s"), R"doc(
det P_h(s) of eq. (8) from the plain product (see `chain_transfer_matrix` for its limits).

Parameters
----------
chain : Chain
    The arm.
s : complex
    Laplace variable (1/time).

Returns
-------
complex
)doc");
}

}  // namespace flexarm::python
