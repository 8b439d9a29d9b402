// SPDX-License-Identifier: MIT
/// \file
/// \brief Bindings of design/design_spec.hpp and design/design_loop.hpp: the model-update loop;
/// design/design_summary.hpp: the closed loop's mode shapes and step summary.
#include <functional>
#include <optional>

#include "bindings.hpp"
#include "flexarm/design/design_loop.hpp"
#include "flexarm/design/design_spec.hpp"
#include "flexarm/design/design_summary.hpp"

namespace flexarm::python {
namespace {

FeedbackStructure feedback_structure(const std::string& name) {
  return enum_from_name<FeedbackStructure>(
      name, {{"static", FeedbackStructure::static_output}, {"observer", FeedbackStructure::observer}}, "feedback", "feedback");
}

/// design/design_summary.hpp: summarize_design and its result types.
void bind_design_summary(py::module_& m) {
  using py::arg;
  using Output = OutputSummary<double>;
  using Step = ReferenceStep<double>;
  using StepSummaryResult = StepResponseSummary<double>;
  py::class_<Output>(m, "OutputSummary", R"doc(
One output's step summary (response/step_summary.hpp) with the response's own error estimate.

Fields that the response does not define (overshoot and rise time of an output that returns to
where it started, a settling time not reached on the grid) are NaN.
)doc")
      .def_readonly("name", &Output::name, "\"commanded\", \"tip_deflection\", \"root_moment\" or \"actuator <k>\"")
      .def_property_readonly("final_value", [](const Output& o) { return o.summary.final_value; }, "exact static value")
      .def_property_readonly("peak", [](const Output& o) { return o.summary.peak; }, "largest |y|, with its sign")
      .def_property_readonly("peak_time", [](const Output& o) { return o.summary.peak_time; }, "time of the peak")
      .def_property_readonly("overshoot", [](const Output& o) { return o.summary.overshoot; }, "fraction of the move")
      .def_property_readonly("rise_time", [](const Output& o) { return o.summary.rise_time; }, "10 % to 90 % of the move")
      .def_property_readonly("settling_time", [](const Output& o) { return o.summary.settling_time; }, "into the 2 % band")
      .def_property_readonly("settled", [](const Output& o) { return o.summary.settled; }, "within the band at the horizon")
      .def_readonly("error_estimate", &Output::error_estimate, "estimated largest error of the output over the grid")
      .def("__repr__", [](const Output& o) {
        return "OutputSummary(" + o.name + ", final_value=" + repr_double(o.summary.final_value) +
               ", peak=" + repr_double(o.summary.peak) + ")";
      });
  py::class_<Step>(m, "ReferenceStep", "The closed loop's response to a unit step of one sensor's reference.")
      .def_readonly("sensor", &Step::sensor, "index of the stepped reference's sensor in the plant")
      .def_readonly("inputs", &Step::inputs, "K(:, sensor): the step of each actuator")
      .def_readonly("commanded", &Step::commanded, "OutputSummary of the commanded sensor")
      .def_readonly("tip_deflection", &Step::tip_deflection, "OutputSummary of w at the last beam's right end")
      .def_readonly("root_moment", &Step::root_moment, "OutputSummary of M at the first beam's left end")
      .def_readonly("actuators", &Step::actuators, "list of OutputSummary: each actuator's whole torque or force");
  py::class_<StepSummaryResult>(m, "StepResponseSummary", R"doc(
The step summary of a design's closed loop (design/design_summary.hpp), or the reason there is
none (``available`` False: the design failed, the loop is not certified stable, or the feedback
is a dynamic compensator).
)doc")
      .def_readonly("available", &StepSummaryResult::available)
      .def_readonly("reason", &StepSummaryResult::reason, "why not, when not available")
      .def_readonly("decay_rate", &StepSummaryResult::decay_rate, "sigma of the horizon's rule (1/time)")
      .def_readonly("horizon", &StepSummaryResult::horizon, "T = decays / sigma (time)")
      .def_readonly("points", &StepSummaryResult::points, "times in [0, T]")
      .def_readonly("tip_element", &StepSummaryResult::tip_element)
      .def_readonly("root_element", &StepSummaryResult::root_element)
      .def_readonly("poles_used", &StepSummaryResult::poles_used)
      .def_readonly("certified", &StepSummaryResult::certified)
      .def_readonly("status", &StepSummaryResult::status)
      .def_readonly("message", &StepSummaryResult::message)
      .def_readonly("steps", &StepSummaryResult::steps, "list of ReferenceStep, one per displacement sensor fed back");
  py::class_<DesignSummary<double>>(m, "DesignSummary", "The closed loop's mode shapes and step summary of a design.")
      .def_readonly("mode_shapes", &DesignSummary<double>::mode_shapes,
                    "list of ModeShape: one per checked mode (higher_modes) with Im >= 0")
      .def_readonly("step", &DesignSummary<double>::step, "StepResponseSummary");
  m.def(
      "summarize_design",
      [](const DesignResult<double>& result, int points_per_beam, int poles, int remainder_order, double decays,
         int points_per_period, int max_points) {
        DesignSummaryOptions<double> o;
        o.points_per_beam = points_per_beam;
        o.poles = poles;
        o.remainder_order = remainder_order;
        o.decays = decays;
        o.points_per_period = points_per_period;
        o.max_points = max_points;
        py::gil_scoped_release release;
        return summarize_design(result, o);
      },
      arg("result"), arg("points_per_beam") = 21, arg("poles") = 20, arg("remainder_order") = 2, arg("decays") = 10.0,
      arg("points_per_period") = 8, arg("max_points") = 20001, R"doc(
The closed-loop mode shapes of a design's checked modes and the summary of a unit step of each
fed-back displacement sensor's reference in u = -K (y - r) (rate references 0): the commanded
output's rise time, overshoot and settling time, the peak tip deflection, root moment and
actuator torque, from the exact time response (design/design_summary.hpp). What
``flexarm_design design`` writes under ``mode_shapes`` and ``step_response``.

Parameters
----------
result : DesignResult
points_per_beam : int, optional
    Mode shape samples along each beam, ends included.
poles : int, optional
    Poles of the expansion.
remainder_order : int, optional
    Quasi-static remainder terms.
decays : float, optional
    Horizon T = decays / sigma, sigma the slowest decay of the roots that can dominate.
points_per_period : int, optional
    Grid points per period of the outermost pole used.
max_points : int, optional
    Cap on the grid.

Returns
-------
DesignSummary
)doc");
}

}  // namespace

void bind_design(py::module_& m) {
  using py::arg;
  using Iteration = DesignIteration<double>;
  using Check = ModeCheck<double>;
  using Result = DesignResult<double>;

  py::class_<DesignSpec>(m, "DesignSpec", R"doc(
What the design loop is asked to achieve (sec. 4.1).

Parameters
----------
targets : sequence of complex
    Desired poles of the modal model (1/time); a complex target stands for its conjugate too.
model_order : int
    States of the modal model (default 2: the dominant pair).
tolerance : float
    Converged when every true dominant pole is within this of its target, relative to
    |target| (dimensionless; default 1e-6, the paper's six decimals on poles of order one).
max_iterations : int
    Iteration limit (default 20).
check_modes : int
    Closed-loop eigenvalues examined beyond the placed poles (the targets and, with an
    observer, its targets; sec. 4.3.3; default 8): see checked_root_count.
light_damping : float
    Damping ratio below which a mode is flagged (dimensionless; default 0.02).
fit : FitOptions
    Sample points of the fit of B.
method : str
    ``"loop"`` (default): the model-update iteration; ``"exact"``: one joint, two target poles,
    the closed-form gains (the loop still runs, for comparison).
stability_margin : float
    Every closed-loop root needs Re s < -stability_margin |s| (default 1e-9).
max_fit_residual : float
    The loop stops (diverged) when the fit residual of B exceeds this (default 0.5).
feedback : str
    ``"static"`` (default): u = -K y, at least model_order sensors; ``"observer"``: an
    observer-based compensator on the modal model (any number of sensors).
observer_targets : sequence of complex
    With ``feedback="observer"``: the observer's poles (1/time), model_order with conjugates.
)doc")
      .def(py::init([](std::vector<complex> targets, int model_order, double tolerance, int max_iterations,
                       int check_modes, double light_damping, const FitOptions& fit, const std::string& method,
                       double stability_margin, double max_fit_residual, const std::string& feedback,
                       std::vector<complex> observer_targets) {
             DesignSpec d;
             d.targets = std::move(targets);
             d.model_order = model_order;
             d.tolerance = tolerance;
             d.max_iterations = max_iterations;
             d.check_modes = check_modes;
             d.light_damping = light_damping;
             d.fit = fit;
             d.method = enum_from_name<DesignMethod>(method, {{"loop", DesignMethod::loop}, {"exact", DesignMethod::exact}},
                                                     "method", "design method");
             d.stability_margin = stability_margin;
             d.max_fit_residual = max_fit_residual;
             d.feedback = feedback_structure(feedback);
             d.observer_targets = std::move(observer_targets);
             return d;
           }),
           arg("targets") = std::vector<complex>{}, arg("model_order") = DesignSpec{}.model_order,
           arg("tolerance") = DesignSpec{}.tolerance, arg("max_iterations") = DesignSpec{}.max_iterations,
           arg("check_modes") = DesignSpec{}.check_modes, arg("light_damping") = DesignSpec{}.light_damping,
           arg("fit") = FitOptions{}, arg("method") = "loop", arg("stability_margin") = DesignSpec{}.stability_margin,
           arg("max_fit_residual") = DesignSpec{}.max_fit_residual, arg("feedback") = "static",
           arg("observer_targets") = std::vector<complex>{})
      .def_property(
          "targets", [](const DesignSpec& d) { return to_array(d.targets); },
          [](DesignSpec& d, std::vector<complex> t) { d.targets = std::move(t); },
          "desired poles (1/time), 1-D complex; a complex target stands for its conjugate")
      .def_readwrite("model_order", &DesignSpec::model_order, "states of the modal model")
      .def_readwrite("tolerance", &DesignSpec::tolerance, "|true - target| / |target| for convergence (dimensionless)")
      .def_readwrite("max_iterations", &DesignSpec::max_iterations, "iteration limit")
      .def_readwrite("check_modes", &DesignSpec::check_modes, "closed-loop eigenvalues examined beyond the placed poles")
      .def("checked_root_count", &checked_root_count<double>, R"doc(
The number of closed-loop roots a design's verdict examines (the lowest in magnitude, certified):
every target with its conjugate, the observer targets too with ``feedback="observer"`` (the
compensator's states are poles of the loop), and ``check_modes`` more, where spillover into the
unmodelled modes shows.

Returns
-------
int
)doc")
      .def_readwrite("light_damping", &DesignSpec::light_damping, "damping ratio flagged as light (dimensionless)")
      .def_readwrite("fit", &DesignSpec::fit, "FitOptions of the modal fit")
      .def_property(
          "method", [](const DesignSpec& d) { return std::string(to_string(d.method)); },
          [](DesignSpec& d, const std::string& name) {
            d.method = enum_from_name<DesignMethod>(name, {{"loop", DesignMethod::loop}, {"exact", DesignMethod::exact}}, "method",
                                                    "design method");
          },
          "\"loop\" or \"exact\"")
      .def_readwrite("stability_margin", &DesignSpec::stability_margin, "required Re s < -margin |s| (dimensionless)")
      .def_readwrite("max_fit_residual", &DesignSpec::max_fit_residual, "fit residual at which the loop stops")
      .def_property(
          "feedback", [](const DesignSpec& d) { return std::string(to_string(d.feedback)); },
          [](DesignSpec& d, const std::string& name) { d.feedback = feedback_structure(name); }, "\"static\" or \"observer\"")
      .def_property(
          "observer_targets", [](const DesignSpec& d) { return to_array(d.observer_targets); },
          [](DesignSpec& d, std::vector<complex> t) { d.observer_targets = std::move(t); },
          "the observer's poles (1/time), 1-D complex; for feedback=\"observer\"")
      .def("__repr__", [](const DesignSpec& d) {
        return "DesignSpec(targets=" + py::repr(py::cast(d.targets)).cast<std::string>() +
               ", model_order=" + std::to_string(d.model_order) + ", tolerance=" + repr_double(d.tolerance) +
               ", max_iterations=" + std::to_string(d.max_iterations) + ")";
      });

  py::class_<Iteration>(m, "DesignIteration", "One iteration of the design loop (Table 4-2 is a list of these).")
      .def_readonly("index", &Iteration::index, "0 is the starting point")
      .def_property_readonly(
          "true_poles", [](const Iteration& i) { return to_array(i.true_poles); },
          "true dominant poles of the exact model with this iteration's gains, tracked to the targets (1/time)")
      .def_property_readonly(
          "model_poles", [](const Iteration& i) { return to_array(i.model_poles); },
          "eigenvalues of the modal model designed on (the previous true poles; 1/time)")
      .def_property_readonly(
          "placed_poles", [](const Iteration& i) { return to_array(i.placed_poles); },
          "the modal model's poles after placement (1/time)")
      .def_property_readonly(
          "requested_poles", [](const Iteration& i) { return to_array(i.requested_poles); },
          "observer designs: the poles asked of the model, corrected by the exact loop's misses (1/time)")
      .def_readonly("position_gain", &Iteration::position_gain, "total kp at the joint after this iteration (torque/rad)")
      .def_readonly("velocity_gain", &Iteration::velocity_gain,
                    "total kv at the joint after this iteration (torque/(rad/time))")
      .def_readonly("fit_residual", &Iteration::fit_residual, "relative residual of the fit of B (dimensionless)")
      .def_readonly("condition", &Iteration::condition, "condition number of the placement (dimensionless)")
      .def_readonly("error", &Iteration::error, "max over targets of |true pole - target| (1/time)")
      .def_readonly("relative_error", &Iteration::relative_error,
                    "max over targets of |true pole - target| / |target| (the stopping rule's; dimensionless)")
      .def_readonly("step", &Iteration::step, "fraction of the placement's gain increment taken (step control)")
      .def_readonly("gains", &Iteration::gains, "K added to the plant so far (actuators x sensors)")
      .def("__repr__", [](const Iteration& i) {
        return "DesignIteration(index=" + std::to_string(i.index) + ", true_poles=" +
               py::repr(py::cast(i.true_poles)).cast<std::string>() + ", error=" + repr_double(i.error) + ")";
      });

  py::class_<Check>(m, "ModeCheck", "A closed-loop eigenvalue examined after the loop (sec. 4.3.3).")
      .def_readonly("eigenvalue", &Check::eigenvalue, "s (1/time)")
      .def_readonly("natural_frequency", &Check::natural_frequency, "|s| (rad/time)")
      .def_readonly("damping_ratio", &Check::damping_ratio,
                    "-Re(s)/|s| (dimensionless); None at s = 0 (a rigid-body mode has no damping ratio)")
      .def_readonly("placed", &Check::placed, "meets a target within the tolerance (relative to |target|)")
      .def_readonly("unstable", &Check::unstable, "Re(s) >= -stability_margin |s|")
      .def_readonly("dominates_targets", &Check::dominates_targets,
                    "not placed, below the targets' natural frequency and slower than they are (sec. 4.3.3)")
      .def_readonly("lightly_damped", &Check::lightly_damped, "stable, not placed, damping ratio below light_damping")
      .def("__repr__", [](const Check& c) {
        return "ModeCheck(eigenvalue=" + repr_complex(c.eigenvalue) + ", damping_ratio=" + (c.damping_ratio ? repr_double(*c.damping_ratio) : std::string("None")) +
               ", placed=" + (c.placed ? "True" : "False") + ")";
      });

  py::class_<DesignVerdict<double>>(m, "DesignVerdict", R"doc(
The verdict on a closed loop (design/verdict.hpp): ``specification_met`` only when the
closed-loop roots are certified, every target is met by one of them, every root is stable and
no other root below the targets decays slower than they do.
)doc")
      .def_readonly("specification_met", &DesignVerdict<double>::specification_met, "all of the conditions below")
      .def_readonly("certified", &DesignVerdict<double>::certified, "the closed-loop root list is certified")
      .def_readonly("targets_met", &DesignVerdict<double>::targets_met, "every target met within the tolerance")
      .def_readonly("stable", &DesignVerdict<double>::stable, "every root has Re s < -stability_margin |s|")
      .def_readonly("targets_dominant", &DesignVerdict<double>::targets_dominant, "no other root dominates the targets")
      .def_readonly("modes", &DesignVerdict<double>::modes, "list of ModeCheck, every root of the list")
      .def_readonly("failures", &DesignVerdict<double>::failures, "list of str: one per failed condition")
      .def_readonly("warnings", &DesignVerdict<double>::warnings, "list of str: lightly damped modes")
      .def("__repr__", [](const DesignVerdict<double>& v) {
        return std::string("DesignVerdict(specification_met=") + (v.specification_met ? "True" : "False") + ")";
      });

  py::class_<ExactJointGains<double>>(m, "ExactJointGains", "The exact kp, kv of one joint for two target poles.")
      .def_readonly("status", &ExactJointGains<double>::status, "converged, or failed with the reason")
      .def_readonly("message", &ExactJointGains<double>::message, "str")
      .def_readonly("position_gain", &ExactJointGains<double>::position_gain, "total kp (torque/rad)")
      .def_readonly("velocity_gain", &ExactJointGains<double>::velocity_gain, "total kv (torque/(rad/time))");

  py::class_<ExactDesign<double>>(m, "ExactDesign", "The exact one-joint design and its verdict.")
      .def_readonly("gains", &ExactDesign<double>::gains, "ExactJointGains")
      .def_readonly("verdict", &ExactDesign<double>::verdict, "DesignVerdict of the closed loop with these gains");

  m.def("exact_joint_gains", &exact_joint_gains<double>, arg("chain"), arg("joint"), arg("targets"), R"doc(
The total kp, kv of joint `joint` that make `targets` roots of the closed loop (closed form).

The characteristic function is affine in the joint's impedance k + kp + (c + kv) s, so two
evaluations give the impedance that makes a target a root, and two target poles fix kp, kv.

Parameters
----------
chain : Chain
    The arm (the joint's current gains are replaced).
joint : int
    Element index of the rotary joint.
targets : sequence of complex
    Two poles, or one complex pole standing for its pair (1/time).

Returns
-------
ExactJointGains
)doc");

  py::class_<Result>(m, "DesignResult", R"doc(
The result of `design`: every iteration, the final gains, the higher-mode check and the status.

``status`` is ``Status.converged`` when the true dominant poles met the targets; otherwise
``max_iterations``, ``diverged`` or ``failed`` with the reason in ``message``.
)doc")
      .def_readonly("status", &Result::status, "Status of the loop")
      .def_readonly("message", &Result::message, "how the loop ended")
      .def_readonly("iterations", &Result::iterations, "list of DesignIteration; [0] is the starting point")
      .def_property_readonly(
          "targets", [](const Result& r) { return to_array(r.targets); }, "the targets with conjugates completed (1/time)")
      .def_readonly("joint", &Result::joint, "element index of the first actuated joint")
      .def_readonly("joint_feedback", &Result::joint_feedback,
                    "whether the plant is one joint torque fed back its own joint's angle and rate")
      .def_readonly("gains", &Result::gains,
                    "K (actuators x sensors): the output feedback u = -K y the design added to the plant")
      .def_readonly("output_condition", &Result::output_condition, "condition number of the last modal model's C")
      .def_property_readonly(
          "feedback", [](const Result& r) { return std::string(to_string(r.feedback)); }, "\"static\" or \"observer\"")
      .def_readonly("compensator", &Result::compensator,
                    "observer designs: the Compensator (closed_loop_plant carries it), else None")
      .def_property_readonly(
          "observer_targets", [](const Result& r) { return to_array(r.observer_targets); },
          "observer designs: the observer targets with conjugates (1/time)")
      .def_property_readonly(
          "unplaced_targets", [](const Result& r) { return to_array(r.unplaced_targets); },
          "static feedback from fewer sensors than model states: the targets (with conjugates) its gains could not place")
      .def_readonly("closed_loop_plant", &Result::closed_loop_plant, "the Plant with the final gains closed around it")
      .def_readonly("position_gain", &Result::position_gain, "final total kp (torque/rad)")
      .def_readonly("velocity_gain", &Result::velocity_gain, "final total kv (torque/(rad/time))")
      .def_readonly("verdict", &Result::verdict, "DesignVerdict of the closed loop with the final gains")
      .def_property_readonly("specification_met", &Result::specification_met, "verdict.specification_met")
      .def_property_readonly(
          "method", [](const Result& r) { return std::string(to_string(r.method)); }, "the route that gave the gains")
      .def_readonly("exact", &Result::exact, "ExactDesign for one joint and two targets, else None")
      .def_property_readonly("higher_modes", &Result::higher_modes,
                             "verdict.modes, a list of ModeCheck: every closed-loop eigenvalue the verdict examined "
                             "(checked_root_count of them)")
      .def_property_readonly("higher_modes_certified", &Result::higher_modes_certified,
                             "verdict.certified: whether the closed-loop eigenvalue list is certified (RootSet.certified)")
      .def_property_readonly("higher_modes_found", &Result::higher_modes_found,
                             "verdict.found: closed-loop roots found in the counting disc")
      .def_property_readonly("higher_modes_counted", &Result::higher_modes_counted,
                             "verdict.counted: closed-loop roots counted there (RootSet.counted_in_disc; None: unresolved)")
      .def_readonly("dominant_placed", &Result::dominant_placed,
                    "the targets are met and no other root dominates them (sec. 4.3.3)")
      .def_readonly("warnings", &Result::warnings, "list of str")
      .def_readonly("closed_loop", &Result::closed_loop, "the Chain with the final gains (None if the loop failed early)")
      .def("__repr__", [](const Result& r) {
        return "DesignResult(status=" + std::string(to_string(r.status)) + ", iterations=" +
               std::to_string(r.iterations.empty() ? 0 : r.iterations.size() - 1) + ", position_gain=" +
               repr_double(r.position_gain) + ", velocity_gain=" + repr_double(r.velocity_gain) + ")";
      });

  static const char* const design_doc = R"doc(
The model-update design loop of sec. 4.1 for one actuated joint with angle and/or rate feedback.

Each iteration: (1) the exact model with the current joint gains; (2) the modal model of the
tracked dominant poles (Lambda, C, B by SVD fit); (3) pole placement on it, ``K C^-1`` giving
physical gain increments on the measured joint angle (kp) and rate (kv); (4) the new true
poles from det P_h(s) = 0. Stops when every true pole is within the tolerance (converged),
when the error grows three times in a row (diverged), or at max_iterations. Afterwards the
lowest ``spec.checked_root_count()`` closed-loop eigenvalues (the placed poles and ``check_modes``
more) are examined (sec. 4.3.3). Runs with the GIL
released.

Parameters
----------
plant : Plant
    The arm with its initial joint gains, the joint's angle and/or rate as sensors (as many
    as ``spec.model_order``) and exactly one joint_torque actuator (or pass
    ``chain, sensors, actuators``).
spec : DesignSpec
    Targets and options.
on_iteration : callable, optional
    Called with each DesignIteration as it completes (progress output); an exception it
    raises ends the run and propagates.

Returns
-------
DesignResult
    Non-convergence is a ``status`` on the result, not an exception.

Raises
------
ValueError
    For a spec the loop cannot run, e.g. ``design/targets: every target must lie in the open
    left half plane``.
)doc";
  const auto run = [](const Plant& plant, const DesignSpec& spec, const std::optional<py::function>& on_iteration) {
    std::function<void(const Iteration&)> callback;
    if (on_iteration)
      callback = [&on_iteration](const Iteration& it) {
        py::gil_scoped_acquire acquire;  // the loop runs with the GIL released
        (*on_iteration)(it);
      };
    py::gil_scoped_release release;
    return design(plant, spec, callback);
  };
  m.def(
      "design",
      [run](const Plant& plant, const DesignSpec& spec, std::optional<py::function> on_iteration) {
        return run(plant, spec, on_iteration);
      },
      arg("plant"), arg("spec"), arg("on_iteration") = py::none(), design_doc);
  m.def(
      "design",
      [run](const Chain& chain, const std::vector<Sensor>& sensors, const std::vector<Actuator>& actuators,
            const DesignSpec& spec, std::optional<py::function> on_iteration) {
        return run(Plant(chain, sensors, actuators), spec, on_iteration);
      },
      arg("chain"), arg("sensors"), arg("actuators"), arg("spec"), arg("on_iteration") = py::none(), design_doc);

  bind_design_summary(m);
}

}  // namespace flexarm::python
