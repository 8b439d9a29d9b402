// SPDX-License-Identifier: MIT
/// \file
/// \brief A dynamic output-feedback compensator closed around a plant: x_c' = A x_c + B y,
/// u = -C x_c (an observer-based controller is one, design/observer_design.hpp).
///
/// Why its own concept: with fewer measurements than modelled modes no static gain places the
/// poles, and the controller has states of its own. Those states are part of the closed loop:
/// its eigenvalues are those of the plant and the compensator together. In the Laplace domain
/// the compensator is the rational gain H(s) = C (sI - A)^{-1} B, so the closed loop's block
/// system is bordered by the compensator's equations,
///
///   [ A_chain(s)          B_u C      ] [x  ]
///   [ -B C_y(s)        sI - A        ] [x_c]  = 0,
///
/// whose determinant, by the Schur complement on the compensator's block, is
/// det(sI - A) det(A_chain(s) + B_u H(s) C_y(s)): the static-feedback system with K replaced by
/// H(s), times a polynomial. That product is entire in s (the poles of H cancel against the
/// zeros of det(sI - A)) and is how plant/plant_characteristic.hpp evaluates it; exactly at an
/// eigenvalue of A (where H is infinite) the dense bordered determinant is taken instead.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "flexarm/errors.hpp"
#include "flexarm/types.hpp"

namespace flexarm {

template <class Scalar>
struct BasicCompensator {
  using RealMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  /// q x q: the compensator's own dynamics (1/time).
  RealMatrix A;
  /// q x p: how the measurements drive its states (per unit of each sensor, per time).
  RealMatrix B;
  /// m x q: u = -C x_c (actuator units per unit state).
  RealMatrix C;

  /// q, the compensator's states.
  int states() const { return static_cast<int>(A.rows()); }

  /// Throws invalid_argument naming `field` unless A is q x q, B q x p, C m x q with q >= 1 and
  /// every entry finite.
  void validate(int inputs, int outputs, const std::string& field) const {
    const int q = states();
    FLEXARM_CHECK(q >= 1 && A.cols() == q, field + "/A", "must be square with at least one row, got " << A.rows() << " x " << A.cols());
    FLEXARM_CHECK(B.rows() == q && B.cols() == outputs, field + "/B",
                  "must be states x sensors (" << q << " x " << outputs << "), got " << B.rows() << " x " << B.cols());
    FLEXARM_CHECK(C.rows() == inputs && C.cols() == q, field + "/C",
                  "must be actuators x states (" << inputs << " x " << q << "), got " << C.rows() << " x " << C.cols());
    FLEXARM_CHECK(A.allFinite(), field + "/A", "has an entry that is not finite");
    FLEXARM_CHECK(B.allFinite(), field + "/B", "has an entry that is not finite");
    FLEXARM_CHECK(C.allFinite(), field + "/C", "has an entry that is not finite");
  }

  /// The compensator at one s: H(s) = C (sI - A)^{-1} B (m x p) and det(sI - A), from one LU.
  struct Evaluation {
    ComplexMatrix<Scalar> gain;
    Complex<Scalar> determinant;
    /// sI - A is singular to working precision (an exactly zero pivot): gain is not computed.
    bool singular = false;
  };

  Evaluation evaluate(const Complex<Scalar>& s) const {
    using Cx = Complex<Scalar>;
    const int q = states();
    ComplexMatrix<Scalar> shifted = -A.template cast<Cx>();
    shifted.diagonal().array() += s;
    const Eigen::PartialPivLU<ComplexMatrix<Scalar>> lu(shifted);
    Evaluation out;
    out.determinant = lu.determinant();
    for (int k = 0; k < q; ++k) out.singular = out.singular || lu.matrixLU()(k, k) == Cx(0);
    if (!out.singular) out.gain = C.template cast<Cx>() * lu.solve(B.template cast<Cx>());
    return out;
  }
};

using Compensator = BasicCompensator<double>;

}  // namespace flexarm
