"""A swashplate for co-simulation with RotorBlade.fmu, built with pythonfmu (a second toolchain).

One mass on a support spring and damper to the frame, driven by the pitch-link force (+Z up):

    m x'' + c x' + k (x - x_r) = F    m = swashplate.mass, k = swashplate.support_stiffness,
                                      c = swashplate.support_damping, F = pitch_link.force,
                                      x_r = swashplate.rest_position (where the servos hold it)

F is held constant over each communication step (zero-order hold) and the step is integrated exactly
(`propagate`), so any coupling error comes from the communication step alone, never from this model.

pythonfmu runs this file inside the host's Python interpreter; keep it to the standard library.
`python -m pythonfmu build -f swashplate_fmu.py` packs it as Swashplate.fmu (see build.py beside it).
"""

from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET

from pythonfmu import DefaultExperiment, Fmi2Causality, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.enums import Fmi2Status

# FMI 2.0 <BaseUnit> exponents of each unit used below.
UNITS = {
    "kg": {"kg": "1"},
    "m": {"m": "1"},
    "m/s": {"m": "1", "s": "-1"},
    "N": {"kg": "1", "m": "1", "s": "-2"},
    "N/m": {"kg": "1", "s": "-2"},
    "N.s/m": {"kg": "1", "s": "-1"},
}


def propagate(x: float, v: float, force: float, mass: float, stiffness: float, damping: float,
              h: float) -> tuple[float, float]:
    """Position (m) and velocity (m/s) after h seconds of m x'' + c x' + k x = F with F constant.

    With alpha = c / 2m, w0^2 = k / m and the deviation y = x - F/k from the static deflection:
        y(h) = e^(-alpha h) [y0 C + (v0 + alpha y0) S],   v(h) = e^(-alpha h) [v0 C - (w0^2 y0 + alpha v0) S]
    where (C, S) = (cos wd h, sin(wd h)/wd) under-damped (wd^2 = w0^2 - alpha^2 > 0), (1, h) critically
    damped, and (cosh r h, sinh(r h)/r) over-damped (r^2 = alpha^2 - w0^2). S stays accurate as wd or r
    goes to zero, so no damping ratio near 1 loses digits. Without a spring (k = 0) the mass drifts.
    """
    if h == 0.0:
        return x, v
    alpha = damping / (2.0 * mass)
    if stiffness == 0.0:
        if damping == 0.0:  # a free mass under constant force
            return x + v * h + 0.5 * force / mass * h * h, v + force / mass * h
        v_terminal = force / damping
        decay = -math.expm1(-2.0 * alpha * h)  # 1 - e^(-c h / m), accurate for small c h / m
        return (x + v_terminal * h + (v - v_terminal) * decay / (2.0 * alpha),
                v_terminal + (v - v_terminal) * (1.0 - decay))

    w0_sq = stiffness / mass
    x_static = force / stiffness
    y = x - x_static
    disc = w0_sq - alpha * alpha
    if disc > 0.0:
        wd = math.sqrt(disc)
        e = math.exp(-alpha * h)
        c, s = e * math.cos(wd * h), e * math.sin(wd * h) / wd
    elif disc == 0.0:
        e = math.exp(-alpha * h)
        c, s = e, e * h
    else:
        r = math.sqrt(-disc)
        if r * h < 1.0:
            e = math.exp(-alpha * h)
            c, s = e * math.cosh(r * h), e * math.sinh(r * h) / r
        else:  # cosh and sinh may overflow where the product with e^(-alpha h) does not
            slow, fast = math.exp((r - alpha) * h), math.exp(-(r + alpha) * h)
            c, s = 0.5 * (slow + fast), 0.5 * (slow - fast) / r
    y_next = y * c + (v + alpha * y) * s
    v_next = v * c - (w0_sq * y + alpha * v) * s
    return x_static + y_next, v_next


class SwashplateReal(Real):
    """A Real with the unit and bounds that pythonfmu 0.7.0's Real does not write."""

    def __init__(self, name: str, unit: str, min: float | None = None, **kwargs):
        super().__init__(name, **kwargs)
        self.unit, self.min = unit, min

    def to_xml(self) -> ET.Element:
        node = super().to_xml()
        real = node.find("Real")
        real.set("unit", self.unit)
        if self.min is not None:
            real.set("min", repr(float(self.min)))
        return node


class Swashplate(Fmi2Slave):
    """The swashplate's share seen by one pitch link: mass, support spring and damper to the frame."""

    author = "RotorBlade project"
    description = ("Swashplate: mass on a support spring and damper to the frame, driven by the pitch-link "
                   "force (+Z up); exact integration over each communication step for a force held constant")
    default_experiment = DefaultExperiment(start_time=0.0, stop_time=1.0, step_size=1e-3)

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # Illustrative defaults (a 1 kg share on a 71 Hz support, damping ratio 0.022): set your own.
        self.mass = 1.0
        self.support_stiffness = 2.0e5
        self.support_damping = 20.0
        self.rest_position = 0.0
        self.initial_position = 0.0
        self.initial_velocity = 0.0
        self.pitch_link_force = 0.0
        self.position = 0.0
        self.velocity = 0.0
        self.refusal = ""  # why the parameters were refused at initialization, if they were
        self.frozen: tuple[float, float, float] | None = None  # (m, k, c) as read at exitInitializationMode

        def add(name, attribute, unit, description, causality, variability=None, min=None):
            self.register_variable(SwashplateReal(
                name, unit, min=min, causality=causality, variability=variability, description=description,
                getter=lambda: getattr(self, attribute), setter=lambda value: setattr(self, attribute, value)))

        parameter, fixed = Fmi2Causality.parameter, Fmi2Variability.fixed
        add("swashplate.mass", "mass", "kg", "Swashplate mass m; must be > 0", parameter, fixed)
        add("swashplate.support_stiffness", "support_stiffness", "N/m",
            "Support spring k from the swashplate to the frame; must be >= 0 (0: no spring)", parameter, fixed, min=0.0)
        add("swashplate.support_damping", "support_damping", "N.s/m",
            "Viscous damper c beside the support spring; must be >= 0", parameter, fixed, min=0.0)
        add("swashplate.rest_position", "rest_position", "m",
            "Height x_r where the support spring is relaxed (+Z up; the servos' setting, e.g. for a collective)",
            parameter, fixed)
        add("swashplate.initial_position", "initial_position", "m",
            "Swashplate position x at the start time (+Z up)", parameter, fixed)
        add("swashplate.initial_velocity", "initial_velocity", "m/s",
            "Swashplate velocity dx/dt at the start time", parameter, fixed)
        add("pitch_link.force", "pitch_link_force", "N",
            "Force of the pitch link on the swashplate (+Z up), held constant over each communication step",
            Fmi2Causality.input)
        # Before the exit of initialization the outputs are the initial values they depend on (an importer
        # such as libcosim passes them on to the connected inputs then).
        for name, attribute, initial, unit, description in (
                ("swashplate.position", "position", "initial_position", "m", "Swashplate position x (+Z up)"),
                ("swashplate.velocity", "velocity", "initial_velocity", "m/s", "Swashplate velocity dx/dt (+Z up)")):
            self.register_variable(SwashplateReal(
                name, unit, causality=Fmi2Causality.output, description=description,
                getter=lambda a=attribute, i=initial: getattr(self, a if self.frozen is not None else i)))

    def parameter_errors(self) -> list[str]:
        """Why the parameters are not physical (empty when they are)."""
        errors = []
        for name, value, unit, allowed, ok in (
            ("swashplate.mass", self.mass, "kg", "> 0", lambda q: q > 0.0),
            ("swashplate.support_stiffness", self.support_stiffness, "N/m", ">= 0", lambda q: q >= 0.0),
            ("swashplate.support_damping", self.support_damping, "N.s/m", ">= 0", lambda q: q >= 0.0),
            ("swashplate.rest_position", self.rest_position, "m", "finite", lambda q: True),
            ("swashplate.initial_position", self.initial_position, "m", "finite", lambda q: True),
            ("swashplate.initial_velocity", self.initial_velocity, "m/s", "finite", lambda q: True),
        ):
            if not (math.isfinite(value) and ok(value)):
                errors.append(f"{name} = {value!r} {unit} is not physical: it must be {allowed}")
        return errors

    def refuse(self, message: str) -> bool:
        """Log an error and fail the call as pythonfmu allows: a do_step returning False is fmi2Discard.

        A Python exception would give fmi2Fatal, after which pythonfmu 0.7.0's fmi2FreeInstance releases
        the instance's Python objects a second time (a crash after a few such instances): never raise.
        pythonfmu passes messages on only when logging is on (loggingOn or fmi2SetDebugLogging), so an
        error also goes to stderr.
        """
        self.log(message, Fmi2Status.error)
        print(f"[{self.instance_name}] Swashplate: {message}", file=sys.stderr)
        return False

    def exit_initialization_mode(self):
        errors = self.parameter_errors()
        if errors:  # pythonfmu cannot return fmi2Error here: every do_step will be refused instead
            self.refusal = "refused: " + "; ".join(errors)
            self.refuse(self.refusal)
            return
        # Fixed parameters: read once here, so a (forbidden) later change cannot reach the physics.
        self.frozen = (self.mass, self.support_stiffness, self.support_damping)
        self.rest = self.rest_position
        self.position, self.velocity = self.initial_position, self.initial_velocity

    def do_step(self, current_time: float, step_size: float) -> bool:
        if self.refusal:
            return self.refuse(self.refusal)
        if self.frozen is None:
            return self.refuse("fmi2DoStep before fmi2ExitInitializationMode")
        if not (math.isfinite(step_size) and step_size >= 0.0):
            return self.refuse(f"communicationStepSize = {step_size!r} s: it must be finite and >= 0")
        if not math.isfinite(self.pitch_link_force):
            return self.refuse(f"pitch_link.force = {self.pitch_link_force!r} N is not finite: step refused")
        try:
            # The same motion about the spring's rest (no spring: the rest drops out).
            position, velocity = propagate(self.position - self.rest, self.velocity, self.pitch_link_force,
                                           *self.frozen, step_size)
            position += self.rest
        except ArithmeticError as error:  # an exception would be fmi2Fatal (see refuse)
            return self.refuse(f"the step from t = {current_time!r} s failed: {error}")
        if not (math.isfinite(position) and math.isfinite(velocity)):
            return self.refuse(f"the state became non-finite at t = {current_time + step_size!r} s: step refused")
        self.position, self.velocity = position, velocity
        return True

    def to_xml(self, model_options=dict()) -> ET.Element:
        """pythonfmu's description plus UnitDefinitions and the outputs' dependencies (none on the input)."""
        root = super().to_xml(model_options)
        units = ET.Element("UnitDefinitions")
        for name in sorted({v.unit for v in self.vars.values()}):
            ET.SubElement(ET.SubElement(units, "Unit", name=name), "BaseUnit", UNITS[name])
        root.insert(list(root).index(root.find("CoSimulation")) + 1, units)

        index = {v.name: str(i + 1) for i, v in enumerate(self.vars.values())}  # ScalarVariable indices
        structure = root.find("ModelStructure")
        for unknown in structure.find("Outputs"):
            unknown.set("dependencies", "")  # outputs are the state: no direct feedthrough of the force
        initial = ET.SubElement(structure, "InitialUnknowns")
        for output, start in (("swashplate.position", "swashplate.initial_position"),
                              ("swashplate.velocity", "swashplate.initial_velocity")):
            ET.SubElement(initial, "Unknown", index=index[output], dependencies=index[start])
        return root
