"""Connecting RotorBlade.fmu and Swashplate.fmu in one OSP libcosim execution (libcosimpy).

Variables are found by name in libcosim's own view of each slave (`execution.slave_variables`), so no model
description has to be read beside the execution.
"""

from __future__ import annotations

from libcosimpy.CosimConstants import success
from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
from libcosimpy.CosimExecution import CosimExecution

# (RotorBlade output, Swashplate input) and (Swashplate output, RotorBlade input): the closed loop.
BLADE_TO_SWASHPLATE = [("pitch_link.force", "pitch_link.force")]
SWASHPLATE_TO_BLADE = [
    ("swashplate.position", "swashplate.position_input"),
    ("swashplate.velocity", "swashplate.velocity_input"),
]


def real_variable(execution: CosimExecution, slave_index: int, name: str, causality: CosimVariableCausality) -> int:
    """The value reference of the Real variable `name` of a slave, checked to have `causality`."""
    found = {v.name.decode(): v for v in execution.slave_variables(slave_index)}
    if name not in found:
        raise LookupError(f"slave {slave_index} has no variable {name!r} (it has {sorted(found)})")
    v = found[name]
    if v.type != CosimVariableType.REAL.value or v.causality != causality.value:
        raise ValueError(f"slave {slave_index}: {name!r} is not a Real {causality.name.lower()} "
                         f"(type {CosimVariableType(v.type).name}, causality {CosimVariableCausality(v.causality).name})")
    return int(v.reference)


def connect_real(execution: CosimExecution, output_index: int, output_name: str, input_index: int,
                 input_name: str) -> None:
    """Connect a Real output of one slave to a Real input of another, by name."""
    out_vr = real_variable(execution, output_index, output_name, CosimVariableCausality.OUTPUT)
    in_vr = real_variable(execution, input_index, input_name, CosimVariableCausality.INPUT)
    if execution.connect_real_variables(output_index, out_vr, input_index, in_vr) != success:
        raise RuntimeError(f"libcosim refused to connect slave {output_index} {output_name!r} to slave "
                           f"{input_index} {input_name!r}")


def connect_rotor_blade_to_swashplate(execution: CosimExecution, blade_index: int, swashplate_index: int) -> None:
    """Close the pitch-link loop between a RotorBlade slave and a Swashplate slave of the same execution.

    RotorBlade `pitch_link.force` -> Swashplate `pitch_link.force`; Swashplate `swashplate.position` and
    `swashplate.velocity` -> RotorBlade `swashplate.position_input` and `swashplate.velocity_input`.

    The RotorBlade slave must run with `device.swashplate` = external: libcosim cannot set Enumerations, so
    load dist/RotorBladeExternalSwashplate.fmu, RotorBlade preset to it (and to the articulated hub with the
    device, the rotor speed from the inputs, a steady start). Both sides agree on the sign: the Swashplate
    takes `pitch_link.force` as the force of the pitch link on the swashplate, positive up (+Z), and reports
    its motion positive up (hub Z).

    libcosim's fixed-step algorithm passes each output to the connected inputs between steps, so each model
    sees the other's value at the start of the step, held over it (the Swashplate integrates that exactly,
    RotorBlade holds the motion with the acceleration the velocity's change implies): the coupling error is
    the communication step's alone, first order in it.

    Raises LookupError when a variable is missing (e.g. a RotorBlade without the external-swashplate
    inputs), ValueError when a variable is not a Real of the needed causality.
    """
    for blade_output, swashplate_input in BLADE_TO_SWASHPLATE:
        connect_real(execution, blade_index, blade_output, swashplate_index, swashplate_input)
    for swashplate_output, blade_input in SWASHPLATE_TO_BLADE:
        connect_real(execution, swashplate_index, swashplate_output, blade_index, blade_input)
