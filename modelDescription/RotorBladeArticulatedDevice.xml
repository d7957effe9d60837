<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RotorBladeArticulatedDevice" guid="{bd45eabc-9bf4-2933-c24c-f76e08ab220b}" description="RotorBlade preset to the articulated hub with the impedance control device in place of the pitch link, rotor speed from the inputs and a steady start (for importers such as OSP libcosim that cannot set Enumerations)" generationTool="RotorBlade fmu-build 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RotorBladeArticulatedDevice" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="N.m3">
      <BaseUnit kg="1" m="4" s="-2"/>
    </Unit>
    <Unit name="N.m4">
      <BaseUnit kg="1" m="5" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m2/s2">
      <BaseUnit m="2" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="HubType">
      <Enumeration>
        <Item name="hingeless" value="1" description="The blade clamped at hub.blade_root_offset from the shaft (cantilever root)"/>
        <Item name="articulated" value="2" description="Flap hinge at hub.flap_hinge_offset, lag hinge hub.lag_hinge_offset further out, the blade root hub.pitch_link_offset + hub.blade_root_offset beyond it (seed Table 1)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="PitchLinkType">
      <Enumeration>
        <Item name="rigid" value="1" description="A rigid pitch link at the pitch horn's tip holds the root pitch (the classical blade)"/>
        <Item name="device" value="2" description="The impedance control device (device.*) in place of the link: the root pitch is an unknown held by the device's springs, its swashplate on the support spring device.support_stiffness"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="DeviceMode">
      <Enumeration>
        <Item name="unlocked" value="1" description="The friction contact never engages: three-body motion"/>
        <Item name="locked" value="2" description="The contact is always engaged: two-body motion while it sticks"/>
        <Item name="switched" value="3" description="The state-switch law of seed Eq. 15 engages and releases the contact"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SwashplateType">
      <Enumeration>
        <Item name="internal" value="1" description="The device's controlled mass on its support spring device.support_stiffness and damper, integrated here"/>
        <Item name="external" value="2" description="Another model's: its motion comes in as swashplate.position_input and swashplate.velocity_input (hub Z), and pitch_link.force, the device's force on it, goes out; device.controlled_mass and device.support_* are not used"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RotorSpeedMode">
      <Enumeration>
        <Item name="schedule" value="1" description="The built-in start-up: constant acceleration rotor.spinup_acceleration for rotor.spinup_duration, then constant speed"/>
        <Item name="input" value="2" description="Rotor speed from rotor.omega_input and rotor.omega_dot_input, held over each communication step"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="InitialState">
      <Enumeration>
        <Item name="undeformed" value="1" description="Start undeformed and at rest relative to the hub (the seed's start-up from rest)"/>
        <Item name="steady" value="2" description="Start from the static centrifugal equilibrium at the rotor speed of the start time"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ModeKind">
      <Enumeration>
        <Item name="axial" value="1" description="Mostly extension"/>
        <Item name="lag" value="2" description="Mostly lag (chordwise) bending"/>
        <Item name="flap" value="3" description="Mostly flap bending"/>
        <Item name="torsion" value="4" description="Mostly torsion"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Discrete events: device engagement and release, stick and slip"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logSolver" description="Substeps, rejected substeps, Newton iterations, step halvings and tangent refreshes of each communication step"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="15" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="blade.length" valueReference="0" description="Blade length R from the root to the tip (seed: 1.1 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="20" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="blade.mass_per_length" valueReference="1" description="Mass per unit length m (seed Appendix C)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0.001" max="10000" start="0.5788"/>
    </ScalarVariable>
    <ScalarVariable name="blade.EI_flap" valueReference="2" description="Flap bending stiffness EI_y' (seed Appendix C: 10.56 N m^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0.001" max="1e9" start="10.56"/>
    </ScalarVariable>
    <ScalarVariable name="blade.EI_lag" valueReference="3" description="Lag (chordwise) bending stiffness EI_z'" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0.001" max="1e9" start="5988"/>
    </ScalarVariable>
    <ScalarVariable name="blade.GJ" valueReference="4" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0.001" max="1e9" start="304.7"/>
    </ScalarVariable>
    <ScalarVariable name="blade.EA" valueReference="5" description="Axial stiffness EA (E = 73.1 GPa times the seed's A)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1" max="1e12" start="1.52779e7"/>
    </ScalarVariable>
    <ScalarVariable name="blade.k_m1_sq" valueReference="6" description="Thickness-wise mass radius of gyration squared k_m1^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="1" start="7.217e-7"/>
    </ScalarVariable>
    <ScalarVariable name="blade.k_m2_sq" valueReference="7" description="Chordwise mass radius of gyration squared k_m2^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="1" start="4.094e-4"/>
    </ScalarVariable>
    <ScalarVariable name="blade.k_A_sq" valueReference="8" description="Polar radius of gyration of the area k_A^2 (trapeze effect)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" max="1" start="4.101e-4"/>
    </ScalarVariable>
    <ScalarVariable name="blade.cg_offset" valueReference="9" description="Centre-of-mass offset e ahead of the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="1.722e-12"/>
    </ScalarVariable>
    <ScalarVariable name="blade.tension_axis_offset" valueReference="10" description="Tension-axis offset e_A ahead of the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1" max="1" start="1.053e-11"/>
    </ScalarVariable>
    <ScalarVariable name="blade.EB1" valueReference="11" description="Section constant E B1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m4" min="0" max="1e9" start="6.90064"/>
    </ScalarVariable>
    <ScalarVariable name="blade.EB2" valueReference="12" description="Section constant E B2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m3" min="-1e9" max="1e9" start="3387.4539999999997"/>
    </ScalarVariable>
    <ScalarVariable name="blade.EC1" valueReference="13" description="Warping rigidity E C1 (seed: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m4" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade.chord" valueReference="14" description="Chord c (seed: 7.53 cm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="2" start="0.0753"/>
    </ScalarVariable>
    <ScalarVariable name="blade.pretwist" valueReference="15" description="Built-in twist rate theta'" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade.elements" valueReference="16" description="Number of finite elements along the span" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="60" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="blade.mesh_grading" valueReference="17" description="Ratio of the tip element's length to the root element's (refines toward the root boundary layer)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1" max="1000" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="blade.structural_damping" valueReference="18" description="Stiffness-proportional structural damping coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.blade_root_offset" valueReference="19" description="Hingeless hub: radial distance of the blade root from the shaft (seed: 0). Articulated: P, from the pitch bearing to the blade root" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.type" valueReference="20" description="Hingeless (cantilever) or fully articulated hub" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="HubType" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="hub.flap_hinge_offset" valueReference="21" description="E*: distance of the flap hinge from the shaft (articulated hub)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="hub.lag_hinge_offset" valueReference="22" description="F: distance of the lag hinge outboard of the flap hinge (articulated hub)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="hub.pitch_link_offset" valueReference="23" description="L: distance of the pitch bearing and pitch horn outboard of the lag hinge (articulated hub)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="hub.pitch_horn_length" valueReference="24" description="d: pitch horn toward the leading edge at the pitch bearing; the rigid pitch link, or the device (device.pitch_link), at its tip holds the root pitch (articulated hub; 0: no link, the root pitch is the controls')" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="hub.flap_hinge_stiffness" valueReference="25" description="Spring about the flap hinge (articulated hub; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.flap_hinge_damping" valueReference="26" description="Damper about the flap hinge (articulated hub; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.lag_hinge_stiffness" valueReference="27" description="Spring about the lag hinge (articulated hub; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hub.lag_damper" valueReference="28" description="Lag damper about the lag hinge (articulated hub; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="device.pitch_link" valueReference="29" description="What holds the pitch horn's tip (articulated hub): a rigid pitch link, or the impedance control device" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PitchLinkType" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="device.mode" valueReference="30" description="Friction contact mode: unlocked, locked or switched (state-switch law)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="DeviceMode" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="device.actuating_mass" valueReference="31" description="Actuating mass m_a (seed Eq. 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="100" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="device.controlled_mass" valueReference="32" description="Controlled mass m_c, the swashplate's share (seed Eq. 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="device.k1" valueReference="33" description="Spring k1 from the pitch horn to the controlled mass (swashplate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e10" start="120000"/>
    </ScalarVariable>
    <ScalarVariable name="device.k2" valueReference="34" description="Spring k2 from the pitch horn to the actuating mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e10" start="2200000"/>
    </ScalarVariable>
    <ScalarVariable name="device.c1" valueReference="35" description="Viscous damper c1 beside k1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="device.c2" valueReference="36" description="Viscous damper c2 beside k2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="device.friction_capacity" valueReference="37" description="Friction capacity F_max = mu N of the piezo-clamped contact" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="device.min_dwell" valueReference="38" description="Minimum time between two switches of the state-switch law (anti-chattering)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="device.support_stiffness" valueReference="39" description="Support spring k_s from the controlled mass (swashplate) to the frame, the servo stiffness; rest at swashplate.position = 0 (0: none, the seed's floating swashplate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1e10" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="device.support_damping" valueReference="40" description="Viscous damper c_s beside the support spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="device.swashplate" valueReference="41" description="Where the device's swashplate is (device.pitch_link = device): integrated here, or another model's, coupled through swashplate.position_input, swashplate.velocity_input and pitch_link.force" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SwashplateType" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="environment.gravity" valueReference="42" description="Gravity along the hub's -Z axis (0: off, the default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.speed_mode" valueReference="43" description="Source of the rotor speed: the built-in start-up schedule or the inputs" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RotorSpeedMode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.spinup_acceleration" valueReference="44" description="Angular acceleration of the start-up schedule (seed: 20.6 rad/s^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="-10000" max="10000" start="20.6"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.spinup_duration" valueReference="45" description="Duration of the start-up; constant speed afterwards (seed: 10 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="initial.state" valueReference="46" description="How the blade starts: undeformed at rest, or in the static equilibrium at the start speed" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InitialState" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="47" description="Largest internal time step of the generalized-alpha integrator (seed: 1 ms)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rho_inf" valueReference="48" description="Spectral radius at infinite frequency of the generalized-alpha scheme (1: no numerical damping)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="49" description="Local error tolerance of the internal steps, relative and absolute: the RMS over the unknowns of each step's error estimate, scaled by solver.tolerance (unit + |q|) with unit blade.length for displacements, 1 rad over the element length for the twist rate and 1 rad for rotations, is held below 1 by shrinking the step (never above solver.step)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-10" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.min_step" valueReference="50" description="Smallest internal step the step-size control may take; a step that fails below it ends in fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.newton_tolerance" valueReference="51" description="Newton tolerance as a fraction of the blade's weight m R g" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="0.5" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="modes.rotor_speed" valueReference="52" description="Rotor speed at which the mode[k] frequencies and damping ratios are computed (linearization about the static equilibrium at the start's collective, with the aerodynamics when on)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0" max="2000" start="206"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="53" description="Damped natural frequency of mode 1 at modes.rotor_speed (rotating frame)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].damping_ratio" valueReference="54" description="Damping ratio of mode 1 at modes.rotor_speed" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].kind" valueReference="55" description="Motion that dominates mode 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Enumeration declaredType="ModeKind"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="56" description="Damped natural frequency of mode 2 at modes.rotor_speed (rotating frame)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].damping_ratio" valueReference="57" description="Damping ratio of mode 2 at modes.rotor_speed" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].kind" valueReference="58" description="Motion that dominates mode 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Enumeration declaredType="ModeKind"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="59" description="Damped natural frequency of mode 3 at modes.rotor_speed (rotating frame)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].damping_ratio" valueReference="60" description="Damping ratio of mode 3 at modes.rotor_speed" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].kind" valueReference="61" description="Motion that dominates mode 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Enumeration declaredType="ModeKind"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="62" description="Damped natural frequency of mode 4 at modes.rotor_speed (rotating frame)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].damping_ratio" valueReference="63" description="Damping ratio of mode 4 at modes.rotor_speed" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].kind" valueReference="64" description="Motion that dominates mode 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Enumeration declaredType="ModeKind"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="65" description="Damped natural frequency of mode 5 at modes.rotor_speed (rotating frame)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].damping_ratio" valueReference="66" description="Damping ratio of mode 5 at modes.rotor_speed" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].kind" valueReference="67" description="Motion that dominates mode 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Enumeration declaredType="ModeKind"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="68" description="Damped natural frequency of mode 6 at modes.rotor_speed (rotating frame)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].damping_ratio" valueReference="69" description="Damping ratio of mode 6 at modes.rotor_speed" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].kind" valueReference="70" description="Motion that dominates mode 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Enumeration declaredType="ModeKind"/>
    </ScalarVariable>
    <ScalarVariable name="aero.enabled" valueReference="71" description="Quasi-steady hover aerodynamics (strip theory, uniform dynamic inflow) on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="aero.air_density" valueReference="72" description="Air density rho" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" max="10" start="1.225"/>
    </ScalarVariable>
    <ScalarVariable name="aero.lift_slope" valueReference="73" description="Lift-curve slope a of the section (thin airfoil: 2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" min="0" max="20" start="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="aero.drag_coefficient" valueReference="74" description="Profile drag coefficient cd0" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="aero.drag_coefficient_1" valueReference="75" description="Linear profile drag term cd1 (cd = cd0 + cd1 alpha + cd2 alpha^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.drag_coefficient_2" valueReference="76" description="Quadratic profile drag term cd2, 1/rad^2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.ac_offset" valueReference="77" description="Aerodynamic centre ahead of the elastic axis (at most one chord either way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.tip_loss" valueReference="78" description="Prandtl tip-loss factor on lift and induced drag" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="aero.inflow_time_constant" valueReference="79" description="Time constant of the first-order uniform inflow (0: quasi-steady momentum inflow)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="10000" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.blade_count" valueReference="80" description="Blades of the rotor: solidity and the thrust the momentum inflow sees (the FMU simulates one blade)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="12" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="aero.hh_amplitude" valueReference="81" description="Higher-harmonic flap load at the tip, A (x/R)^2 cos(N psi + phase): stands for the N/rev vibratory loads" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="aero.hh_harmonic" valueReference="82" description="Harmonic number N (per rev) of the higher-harmonic load" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="aero.hh_phase" valueReference="83" description="Phase of the higher-harmonic load" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_input" valueReference="84" description="Rotor speed when rotor.speed_mode = input" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega_dot_input" valueReference="85" description="Rotor angular acceleration when rotor.speed_mode = input" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip.force_flap" valueReference="86" description="External tip force along the blade's flap axis (up)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tip.force_lag" valueReference="87" description="External tip force along the blade's lag axis (toward the leading edge)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.collective" valueReference="88" description="Collective pitch theta0 from the swashplate" causality="input" variability="continuous">
      <Real unit="rad" min="-0.7853981633974483" max="0.7853981633974483" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.cyclic_cos" valueReference="89" description="Cyclic pitch theta1c (multiplies cos psi)" causality="input" variability="continuous">
      <Real unit="rad" min="-0.7853981633974483" max="0.7853981633974483" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control.cyclic_sin" valueReference="90" description="Cyclic pitch theta1s (multiplies sin psi)" causality="input" variability="continuous">
      <Real unit="rad" min="-0.7853981633974483" max="0.7853981633974483" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].load_flap" valueReference="91" description="External flap load per unit length at x/R = 0.0 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].load_lag" valueReference="92" description="External lag load per unit length at x/R = 0.0" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].load_pitch" valueReference="93" description="External pitching moment per unit length about the elastic axis at x/R = 0.0" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].load_flap" valueReference="94" description="External flap load per unit length at x/R = 0.1 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].load_lag" valueReference="95" description="External lag load per unit length at x/R = 0.1" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].load_pitch" valueReference="96" description="External pitching moment per unit length about the elastic axis at x/R = 0.1" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].load_flap" valueReference="97" description="External flap load per unit length at x/R = 0.2 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].load_lag" valueReference="98" description="External lag load per unit length at x/R = 0.2" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].load_pitch" valueReference="99" description="External pitching moment per unit length about the elastic axis at x/R = 0.2" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].load_flap" valueReference="100" description="External flap load per unit length at x/R = 0.3 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].load_lag" valueReference="101" description="External lag load per unit length at x/R = 0.3" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].load_pitch" valueReference="102" description="External pitching moment per unit length about the elastic axis at x/R = 0.3" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].load_flap" valueReference="103" description="External flap load per unit length at x/R = 0.4 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].load_lag" valueReference="104" description="External lag load per unit length at x/R = 0.4" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].load_pitch" valueReference="105" description="External pitching moment per unit length about the elastic axis at x/R = 0.4" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].load_flap" valueReference="106" description="External flap load per unit length at x/R = 0.5 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].load_lag" valueReference="107" description="External lag load per unit length at x/R = 0.5" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].load_pitch" valueReference="108" description="External pitching moment per unit length about the elastic axis at x/R = 0.5" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].load_flap" valueReference="109" description="External flap load per unit length at x/R = 0.6 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].load_lag" valueReference="110" description="External lag load per unit length at x/R = 0.6" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].load_pitch" valueReference="111" description="External pitching moment per unit length about the elastic axis at x/R = 0.6" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].load_flap" valueReference="112" description="External flap load per unit length at x/R = 0.7 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].load_lag" valueReference="113" description="External lag load per unit length at x/R = 0.7" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].load_pitch" valueReference="114" description="External pitching moment per unit length about the elastic axis at x/R = 0.7" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].load_flap" valueReference="115" description="External flap load per unit length at x/R = 0.8 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].load_lag" valueReference="116" description="External lag load per unit length at x/R = 0.8" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].load_pitch" valueReference="117" description="External pitching moment per unit length about the elastic axis at x/R = 0.8" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].load_flap" valueReference="118" description="External flap load per unit length at x/R = 0.9 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].load_lag" valueReference="119" description="External lag load per unit length at x/R = 0.9" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].load_pitch" valueReference="120" description="External pitching moment per unit length about the elastic axis at x/R = 0.9" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].load_flap" valueReference="121" description="External flap load per unit length at x/R = 1.0 (interpolated linearly between stations)" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].load_lag" valueReference="122" description="External lag load per unit length at x/R = 1.0" causality="input" variability="continuous">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].load_pitch" valueReference="123" description="External pitching moment per unit length about the elastic axis at x/R = 1.0" causality="input" variability="continuous">
      <Real unit="N.m/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="swashplate.position_input" valueReference="124" description="External swashplate's height at the pitch link, hub Z (device.swashplate = external; unused otherwise); held over the step with swashplate.velocity_input and the acceleration their change implies" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="swashplate.velocity_input" valueReference="125" description="Rate of swashplate.position_input (device.swashplate = external)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.omega" valueReference="126" description="Rotor speed Omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.azimuth" valueReference="127" description="Rotor azimuth psi (not wrapped)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="tip.axial" valueReference="128" description="Elastic axial displacement u of the tip" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.lag" valueReference="129" description="Lag deflection v of the tip" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.flap" valueReference="130" description="Flap deflection w of the tip" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.twist" valueReference="131" description="Elastic twist phi of the tip" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="root.tension" valueReference="132" description="Tension at the root, from equilibrium of the whole blade" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.lag_shear" valueReference="133" description="Lag shear force at the root" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.flap_shear" valueReference="134" description="Flap shear force at the root" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="root.torque" valueReference="135" description="Torque about the elastic axis at the root" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.flap_moment" valueReference="136" description="Flap bending moment at the root" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.lag_moment" valueReference="137" description="Lag bending moment at the root" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hub.force_x" valueReference="138" description="Force of the blade on the hub, hub X (aft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hub.force_y" valueReference="139" description="Force of the blade on the hub, hub Y (starboard)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hub.force_z" valueReference="140" description="Force of the blade on the hub, hub Z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hub.moment_x" valueReference="141" description="Moment of the blade on the hub about its centre, hub X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hub.moment_y" valueReference="142" description="Moment of the blade on the hub about its centre, hub Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hub.moment_z" valueReference="143" description="Moment of the blade on the hub about its centre, hub Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.flap" valueReference="144" description="Flap hinge angle beta, positive up (articulated hub; 0 hingeless)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.lag" valueReference="145" description="Lag hinge angle zeta of seed Table 1 (articulated hub; 0 hingeless)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.flap_rate" valueReference="146" description="Flap hinge rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.lag_rate" valueReference="147" description="Lag hinge rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.flap_moment" valueReference="148" description="Moment of the flap hinge's spring and damper on the blade's flapping" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.lag_moment" valueReference="149" description="Moment of the lag hinge's spring and lag damper" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="root.pitch" valueReference="150" description="Root pitch theta: the controls, plus the pitch link's pitch-flap and pitch-lag couplings (articulated hub)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_horn.displacement" valueReference="151" description="Height of the pitch horn's tip (the link's or the device's attachment, w_bl) above its place at zero hinge angles and pitch, hub Z (articulated hub with a pitch horn; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_horn.velocity" valueReference="152" description="Rate of pitch_horn.displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_link.force" valueReference="153" description="Force of the pitch link on the swashplate, positive up (hub +Z): the rigid link's, or the device's through k1, c1 and the actuating mass's friction (device.pitch_link = device; with device.swashplate = external the force for the swashplate's model); articulated hub with a pitch horn, 0 otherwise" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.position" valueReference="154" description="Actuating mass position x_a, hub Z (device.pitch_link = device; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.velocity" valueReference="155" description="Actuating mass velocity dx_a/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="swashplate.position" valueReference="156" description="Controlled mass (swashplate) position x_c, hub Z (device.pitch_link = device; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="swashplate.velocity" valueReference="157" description="Controlled mass (swashplate) velocity dx_c/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="device.friction_force" valueReference="158" description="Friction force F_f on the controlled mass (seed Eq. 14)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="device.switch_indicator" valueReference="159" description="State-switch indicator C = x_c' (x_a' - x_c') (seed Eq. 15)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <ScalarVariable name="device.force_on_blade" valueReference="160" description="Force of the device's springs and dampers on the pitch horn's tip, positive up (hub +Z)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="device.dissipated_energy" valueReference="161" description="Energy dissipated by friction and the viscous dampers since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="device.friction_dissipated_energy" valueReference="162" description="Energy dissipated by friction since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="device.work_on_blade" valueReference="163" description="Work done on the blade by the device since the start (minus the pitch horn's work on the device)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="device.stored_energy" valueReference="164" description="Kinetic energy of the device's masses plus the energy of its springs (with device.swashplate = external: the actuating mass, k1 and k2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="device.swashplate_work" valueReference="165" description="Work done on the device by the external swashplate since the start (device.swashplate = external; 0 otherwise): it and minus device.work_on_blade go into device.stored_energy and device.dissipated_energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="166" description="Kinetic energy of the blade's absolute motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.strain" valueReference="167" description="Strain energy of the blade" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.rotating_frame" valueReference="168" description="Energy in the rotating frame T2 - T0 + U (conserved at constant speed without damping or loads)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="aero.thrust" valueReference="169" description="Thrust of the whole rotor (rotor.blade_count identical blades)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="aero.torque" valueReference="170" description="Aerodynamic torque of the whole rotor" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="aero.power" valueReference="171" description="Aerodynamic power of the whole rotor" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="aero.CT" valueReference="172" description="Thrust coefficient T / (rho pi R^2 (Omega R)^2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="aero.CQ" valueReference="173" description="Torque coefficient Q / (rho pi R^2 (Omega R)^2 R)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="aero.inflow_ratio" valueReference="174" description="Uniform inflow ratio lambda" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="solver.steps" valueReference="175" description="Internal steps of the blade's integrator accepted since the initialization (part of the FMU state)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="solver.rejected_steps" valueReference="176" description="Internal steps rejected by the step-size control (error estimate above solver.tolerance, or Newton failing) since the initialization (part of the FMU state)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="solver.newton_iterations" valueReference="177" description="Newton iterations of the blade's integrator since the initialization (part of the FMU state)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="device.engaged" valueReference="178" description="Whether the device's friction contact is engaged (device.pitch_link = device)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="station[1].flap" valueReference="179" description="Flap deflection w at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].lag" valueReference="180" description="Lag deflection v at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].twist" valueReference="181" description="Elastic twist phi at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].flap_moment" valueReference="182" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].lag_moment" valueReference="183" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].flap_shear" valueReference="184" description="Flap shear force at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].lag_shear" valueReference="185" description="Lag shear force at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].torque" valueReference="186" description="Torque about the elastic axis at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].tension" valueReference="187" description="Tension at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].flap_moment_nd" valueReference="188" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].flap_shear_nd" valueReference="189" description="Flap shear / (m Omega^2 R) at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].lag_moment_nd" valueReference="190" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].lag_shear_nd" valueReference="191" description="Lag shear / (m Omega^2 R) at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[1].aero_lift" valueReference="192" description="Aerodynamic lift per unit length (up) at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].aero_drag" valueReference="193" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].aero_moment" valueReference="194" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].flap" valueReference="195" description="Flap deflection w at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].lag" valueReference="196" description="Lag deflection v at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].twist" valueReference="197" description="Elastic twist phi at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].flap_moment" valueReference="198" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].lag_moment" valueReference="199" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].flap_shear" valueReference="200" description="Flap shear force at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].lag_shear" valueReference="201" description="Lag shear force at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].torque" valueReference="202" description="Torque about the elastic axis at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].tension" valueReference="203" description="Tension at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].flap_moment_nd" valueReference="204" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].flap_shear_nd" valueReference="205" description="Flap shear / (m Omega^2 R) at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].lag_moment_nd" valueReference="206" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].lag_shear_nd" valueReference="207" description="Lag shear / (m Omega^2 R) at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[2].aero_lift" valueReference="208" description="Aerodynamic lift per unit length (up) at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].aero_drag" valueReference="209" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].aero_moment" valueReference="210" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].flap" valueReference="211" description="Flap deflection w at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].lag" valueReference="212" description="Lag deflection v at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].twist" valueReference="213" description="Elastic twist phi at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].flap_moment" valueReference="214" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].lag_moment" valueReference="215" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].flap_shear" valueReference="216" description="Flap shear force at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].lag_shear" valueReference="217" description="Lag shear force at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].torque" valueReference="218" description="Torque about the elastic axis at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].tension" valueReference="219" description="Tension at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].flap_moment_nd" valueReference="220" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].flap_shear_nd" valueReference="221" description="Flap shear / (m Omega^2 R) at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].lag_moment_nd" valueReference="222" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].lag_shear_nd" valueReference="223" description="Lag shear / (m Omega^2 R) at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[3].aero_lift" valueReference="224" description="Aerodynamic lift per unit length (up) at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].aero_drag" valueReference="225" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].aero_moment" valueReference="226" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].flap" valueReference="227" description="Flap deflection w at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].lag" valueReference="228" description="Lag deflection v at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].twist" valueReference="229" description="Elastic twist phi at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].flap_moment" valueReference="230" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].lag_moment" valueReference="231" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].flap_shear" valueReference="232" description="Flap shear force at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].lag_shear" valueReference="233" description="Lag shear force at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].torque" valueReference="234" description="Torque about the elastic axis at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].tension" valueReference="235" description="Tension at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].flap_moment_nd" valueReference="236" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].flap_shear_nd" valueReference="237" description="Flap shear / (m Omega^2 R) at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].lag_moment_nd" valueReference="238" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].lag_shear_nd" valueReference="239" description="Lag shear / (m Omega^2 R) at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[4].aero_lift" valueReference="240" description="Aerodynamic lift per unit length (up) at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].aero_drag" valueReference="241" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].aero_moment" valueReference="242" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].flap" valueReference="243" description="Flap deflection w at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].lag" valueReference="244" description="Lag deflection v at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].twist" valueReference="245" description="Elastic twist phi at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].flap_moment" valueReference="246" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].lag_moment" valueReference="247" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].flap_shear" valueReference="248" description="Flap shear force at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].lag_shear" valueReference="249" description="Lag shear force at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].torque" valueReference="250" description="Torque about the elastic axis at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].tension" valueReference="251" description="Tension at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].flap_moment_nd" valueReference="252" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].flap_shear_nd" valueReference="253" description="Flap shear / (m Omega^2 R) at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].lag_moment_nd" valueReference="254" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].lag_shear_nd" valueReference="255" description="Lag shear / (m Omega^2 R) at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[5].aero_lift" valueReference="256" description="Aerodynamic lift per unit length (up) at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].aero_drag" valueReference="257" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].aero_moment" valueReference="258" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].flap" valueReference="259" description="Flap deflection w at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].lag" valueReference="260" description="Lag deflection v at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].twist" valueReference="261" description="Elastic twist phi at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].flap_moment" valueReference="262" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].lag_moment" valueReference="263" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].flap_shear" valueReference="264" description="Flap shear force at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].lag_shear" valueReference="265" description="Lag shear force at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].torque" valueReference="266" description="Torque about the elastic axis at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].tension" valueReference="267" description="Tension at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].flap_moment_nd" valueReference="268" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].flap_shear_nd" valueReference="269" description="Flap shear / (m Omega^2 R) at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].lag_moment_nd" valueReference="270" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].lag_shear_nd" valueReference="271" description="Lag shear / (m Omega^2 R) at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[6].aero_lift" valueReference="272" description="Aerodynamic lift per unit length (up) at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].aero_drag" valueReference="273" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[6].aero_moment" valueReference="274" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].flap" valueReference="275" description="Flap deflection w at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].lag" valueReference="276" description="Lag deflection v at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].twist" valueReference="277" description="Elastic twist phi at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].flap_moment" valueReference="278" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].lag_moment" valueReference="279" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].flap_shear" valueReference="280" description="Flap shear force at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].lag_shear" valueReference="281" description="Lag shear force at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].torque" valueReference="282" description="Torque about the elastic axis at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].tension" valueReference="283" description="Tension at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].flap_moment_nd" valueReference="284" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].flap_shear_nd" valueReference="285" description="Flap shear / (m Omega^2 R) at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].lag_moment_nd" valueReference="286" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].lag_shear_nd" valueReference="287" description="Lag shear / (m Omega^2 R) at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[7].aero_lift" valueReference="288" description="Aerodynamic lift per unit length (up) at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].aero_drag" valueReference="289" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[7].aero_moment" valueReference="290" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].flap" valueReference="291" description="Flap deflection w at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].lag" valueReference="292" description="Lag deflection v at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].twist" valueReference="293" description="Elastic twist phi at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].flap_moment" valueReference="294" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].lag_moment" valueReference="295" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].flap_shear" valueReference="296" description="Flap shear force at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].lag_shear" valueReference="297" description="Lag shear force at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].torque" valueReference="298" description="Torque about the elastic axis at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].tension" valueReference="299" description="Tension at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].flap_moment_nd" valueReference="300" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].flap_shear_nd" valueReference="301" description="Flap shear / (m Omega^2 R) at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].lag_moment_nd" valueReference="302" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].lag_shear_nd" valueReference="303" description="Lag shear / (m Omega^2 R) at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[8].aero_lift" valueReference="304" description="Aerodynamic lift per unit length (up) at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].aero_drag" valueReference="305" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[8].aero_moment" valueReference="306" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].flap" valueReference="307" description="Flap deflection w at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].lag" valueReference="308" description="Lag deflection v at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].twist" valueReference="309" description="Elastic twist phi at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].flap_moment" valueReference="310" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].lag_moment" valueReference="311" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].flap_shear" valueReference="312" description="Flap shear force at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].lag_shear" valueReference="313" description="Lag shear force at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].torque" valueReference="314" description="Torque about the elastic axis at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].tension" valueReference="315" description="Tension at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].flap_moment_nd" valueReference="316" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].flap_shear_nd" valueReference="317" description="Flap shear / (m Omega^2 R) at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].lag_moment_nd" valueReference="318" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].lag_shear_nd" valueReference="319" description="Lag shear / (m Omega^2 R) at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[9].aero_lift" valueReference="320" description="Aerodynamic lift per unit length (up) at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].aero_drag" valueReference="321" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[9].aero_moment" valueReference="322" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].flap" valueReference="323" description="Flap deflection w at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].lag" valueReference="324" description="Lag deflection v at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].twist" valueReference="325" description="Elastic twist phi at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].flap_moment" valueReference="326" description="Flap bending moment, from equilibrium of the part outboard at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].lag_moment" valueReference="327" description="Lag bending moment, from equilibrium of the part outboard at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].flap_shear" valueReference="328" description="Flap shear force at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].lag_shear" valueReference="329" description="Lag shear force at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].torque" valueReference="330" description="Torque about the elastic axis at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].tension" valueReference="331" description="Tension at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].flap_moment_nd" valueReference="332" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].flap_shear_nd" valueReference="333" description="Flap shear / (m Omega^2 R) at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].lag_moment_nd" valueReference="334" description="Lag bending moment / (m Omega^2 R^2) at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].lag_shear_nd" valueReference="335" description="Lag shear / (m Omega^2 R) at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[10].aero_lift" valueReference="336" description="Aerodynamic lift per unit length (up) at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].aero_drag" valueReference="337" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[10].aero_moment" valueReference="338" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 0.9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].flap" valueReference="339" description="Flap deflection w at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].lag" valueReference="340" description="Lag deflection v at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].twist" valueReference="341" description="Elastic twist phi at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].flap_moment" valueReference="342" description="Flap bending moment, from equilibrium of the part outboard at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].lag_moment" valueReference="343" description="Lag bending moment, from equilibrium of the part outboard at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].flap_shear" valueReference="344" description="Flap shear force at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].lag_shear" valueReference="345" description="Lag shear force at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].torque" valueReference="346" description="Torque about the elastic axis at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].tension" valueReference="347" description="Tension at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].flap_moment_nd" valueReference="348" description="Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4 at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].flap_shear_nd" valueReference="349" description="Flap shear / (m Omega^2 R) at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].lag_moment_nd" valueReference="350" description="Lag bending moment / (m Omega^2 R^2) at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].lag_shear_nd" valueReference="351" description="Lag shear / (m Omega^2 R) at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="station[11].aero_lift" valueReference="352" description="Aerodynamic lift per unit length (up) at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].aero_drag" valueReference="353" description="Aerodynamic in-plane force per unit length, profile plus induced drag (aft) at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="station[11].aero_moment" valueReference="354" description="Aerodynamic pitching moment per unit length about the elastic axis (nose up) at x/R = 1.0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="" dependenciesKind=""/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="" dependenciesKind=""/>
      <Unknown index="154" dependencies="" dependenciesKind=""/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="" dependenciesKind=""/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
      <Unknown index="163" dependencies="" dependenciesKind=""/>
      <Unknown index="164" dependencies="" dependenciesKind=""/>
      <Unknown index="165" dependencies="" dependenciesKind=""/>
      <Unknown index="166" dependencies="" dependenciesKind=""/>
      <Unknown index="167" dependencies="" dependenciesKind=""/>
      <Unknown index="168" dependencies="" dependenciesKind=""/>
      <Unknown index="169" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="" dependenciesKind=""/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="188" dependencies="" dependenciesKind=""/>
      <Unknown index="189" dependencies="" dependenciesKind=""/>
      <Unknown index="190" dependencies="" dependenciesKind=""/>
      <Unknown index="191" dependencies="" dependenciesKind=""/>
      <Unknown index="192" dependencies="" dependenciesKind=""/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="" dependenciesKind=""/>
      <Unknown index="195" dependencies="" dependenciesKind=""/>
      <Unknown index="196" dependencies="" dependenciesKind=""/>
      <Unknown index="197" dependencies="" dependenciesKind=""/>
      <Unknown index="198" dependencies="" dependenciesKind=""/>
      <Unknown index="199" dependencies="" dependenciesKind=""/>
      <Unknown index="200" dependencies="" dependenciesKind=""/>
      <Unknown index="201" dependencies="" dependenciesKind=""/>
      <Unknown index="202" dependencies="" dependenciesKind=""/>
      <Unknown index="203" dependencies="" dependenciesKind=""/>
      <Unknown index="204" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
      <Unknown index="209" dependencies="" dependenciesKind=""/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="" dependenciesKind=""/>
      <Unknown index="212" dependencies="" dependenciesKind=""/>
      <Unknown index="213" dependencies="" dependenciesKind=""/>
      <Unknown index="214" dependencies="" dependenciesKind=""/>
      <Unknown index="215" dependencies="" dependenciesKind=""/>
      <Unknown index="216" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="218" dependencies="" dependenciesKind=""/>
      <Unknown index="219" dependencies="" dependenciesKind=""/>
      <Unknown index="220" dependencies="" dependenciesKind=""/>
      <Unknown index="221" dependencies="" dependenciesKind=""/>
      <Unknown index="222" dependencies="" dependenciesKind=""/>
      <Unknown index="223" dependencies="" dependenciesKind=""/>
      <Unknown index="224" dependencies="" dependenciesKind=""/>
      <Unknown index="225" dependencies="" dependenciesKind=""/>
      <Unknown index="226" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="228" dependencies="" dependenciesKind=""/>
      <Unknown index="229" dependencies="" dependenciesKind=""/>
      <Unknown index="230" dependencies="" dependenciesKind=""/>
      <Unknown index="231" dependencies="" dependenciesKind=""/>
      <Unknown index="232" dependencies="" dependenciesKind=""/>
      <Unknown index="233" dependencies="" dependenciesKind=""/>
      <Unknown index="234" dependencies="" dependenciesKind=""/>
      <Unknown index="235" dependencies="" dependenciesKind=""/>
      <Unknown index="236" dependencies="" dependenciesKind=""/>
      <Unknown index="237" dependencies="" dependenciesKind=""/>
      <Unknown index="238" dependencies="" dependenciesKind=""/>
      <Unknown index="239" dependencies="" dependenciesKind=""/>
      <Unknown index="240" dependencies="" dependenciesKind=""/>
      <Unknown index="241" dependencies="" dependenciesKind=""/>
      <Unknown index="242" dependencies="" dependenciesKind=""/>
      <Unknown index="243" dependencies="" dependenciesKind=""/>
      <Unknown index="244" dependencies="" dependenciesKind=""/>
      <Unknown index="245" dependencies="" dependenciesKind=""/>
      <Unknown index="246" dependencies="" dependenciesKind=""/>
      <Unknown index="247" dependencies="" dependenciesKind=""/>
      <Unknown index="248" dependencies="" dependenciesKind=""/>
      <Unknown index="249" dependencies="" dependenciesKind=""/>
      <Unknown index="250" dependencies="" dependenciesKind=""/>
      <Unknown index="251" dependencies="" dependenciesKind=""/>
      <Unknown index="252" dependencies="" dependenciesKind=""/>
      <Unknown index="253" dependencies="" dependenciesKind=""/>
      <Unknown index="254" dependencies="" dependenciesKind=""/>
      <Unknown index="255" dependencies="" dependenciesKind=""/>
      <Unknown index="256" dependencies="" dependenciesKind=""/>
      <Unknown index="257" dependencies="" dependenciesKind=""/>
      <Unknown index="258" dependencies="" dependenciesKind=""/>
      <Unknown index="259" dependencies="" dependenciesKind=""/>
      <Unknown index="260" dependencies="" dependenciesKind=""/>
      <Unknown index="261" dependencies="" dependenciesKind=""/>
      <Unknown index="262" dependencies="" dependenciesKind=""/>
      <Unknown index="263" dependencies="" dependenciesKind=""/>
      <Unknown index="264" dependencies="" dependenciesKind=""/>
      <Unknown index="265" dependencies="" dependenciesKind=""/>
      <Unknown index="266" dependencies="" dependenciesKind=""/>
      <Unknown index="267" dependencies="" dependenciesKind=""/>
      <Unknown index="268" dependencies="" dependenciesKind=""/>
      <Unknown index="269" dependencies="" dependenciesKind=""/>
      <Unknown index="270" dependencies="" dependenciesKind=""/>
      <Unknown index="271" dependencies="" dependenciesKind=""/>
      <Unknown index="272" dependencies="" dependenciesKind=""/>
      <Unknown index="273" dependencies="" dependenciesKind=""/>
      <Unknown index="274" dependencies="" dependenciesKind=""/>
      <Unknown index="275" dependencies="" dependenciesKind=""/>
      <Unknown index="276" dependencies="" dependenciesKind=""/>
      <Unknown index="277" dependencies="" dependenciesKind=""/>
      <Unknown index="278" dependencies="" dependenciesKind=""/>
      <Unknown index="279" dependencies="" dependenciesKind=""/>
      <Unknown index="280" dependencies="" dependenciesKind=""/>
      <Unknown index="281" dependencies="" dependenciesKind=""/>
      <Unknown index="282" dependencies="" dependenciesKind=""/>
      <Unknown index="283" dependencies="" dependenciesKind=""/>
      <Unknown index="284" dependencies="" dependenciesKind=""/>
      <Unknown index="285" dependencies="" dependenciesKind=""/>
      <Unknown index="286" dependencies="" dependenciesKind=""/>
      <Unknown index="287" dependencies="" dependenciesKind=""/>
      <Unknown index="288" dependencies="" dependenciesKind=""/>
      <Unknown index="289" dependencies="" dependenciesKind=""/>
      <Unknown index="290" dependencies="" dependenciesKind=""/>
      <Unknown index="291" dependencies="" dependenciesKind=""/>
      <Unknown index="292" dependencies="" dependenciesKind=""/>
      <Unknown index="293" dependencies="" dependenciesKind=""/>
      <Unknown index="294" dependencies="" dependenciesKind=""/>
      <Unknown index="295" dependencies="" dependenciesKind=""/>
      <Unknown index="296" dependencies="" dependenciesKind=""/>
      <Unknown index="297" dependencies="" dependenciesKind=""/>
      <Unknown index="298" dependencies="" dependenciesKind=""/>
      <Unknown index="299" dependencies="" dependenciesKind=""/>
      <Unknown index="300" dependencies="" dependenciesKind=""/>
      <Unknown index="301" dependencies="" dependenciesKind=""/>
      <Unknown index="302" dependencies="" dependenciesKind=""/>
      <Unknown index="303" dependencies="" dependenciesKind=""/>
      <Unknown index="304" dependencies="" dependenciesKind=""/>
      <Unknown index="305" dependencies="" dependenciesKind=""/>
      <Unknown index="306" dependencies="" dependenciesKind=""/>
      <Unknown index="307" dependencies="" dependenciesKind=""/>
      <Unknown index="308" dependencies="" dependenciesKind=""/>
      <Unknown index="309" dependencies="" dependenciesKind=""/>
      <Unknown index="310" dependencies="" dependenciesKind=""/>
      <Unknown index="311" dependencies="" dependenciesKind=""/>
      <Unknown index="312" dependencies="" dependenciesKind=""/>
      <Unknown index="313" dependencies="" dependenciesKind=""/>
      <Unknown index="314" dependencies="" dependenciesKind=""/>
      <Unknown index="315" dependencies="" dependenciesKind=""/>
      <Unknown index="316" dependencies="" dependenciesKind=""/>
      <Unknown index="317" dependencies="" dependenciesKind=""/>
      <Unknown index="318" dependencies="" dependenciesKind=""/>
      <Unknown index="319" dependencies="" dependenciesKind=""/>
      <Unknown index="320" dependencies="" dependenciesKind=""/>
      <Unknown index="321" dependencies="" dependenciesKind=""/>
      <Unknown index="322" dependencies="" dependenciesKind=""/>
      <Unknown index="323" dependencies="" dependenciesKind=""/>
      <Unknown index="324" dependencies="" dependenciesKind=""/>
      <Unknown index="325" dependencies="" dependenciesKind=""/>
      <Unknown index="326" dependencies="" dependenciesKind=""/>
      <Unknown index="327" dependencies="" dependenciesKind=""/>
      <Unknown index="328" dependencies="" dependenciesKind=""/>
      <Unknown index="329" dependencies="" dependenciesKind=""/>
      <Unknown index="330" dependencies="" dependenciesKind=""/>
      <Unknown index="331" dependencies="" dependenciesKind=""/>
      <Unknown index="332" dependencies="" dependenciesKind=""/>
      <Unknown index="333" dependencies="" dependenciesKind=""/>
      <Unknown index="334" dependencies="" dependenciesKind=""/>
      <Unknown index="335" dependencies="" dependenciesKind=""/>
      <Unknown index="336" dependencies="" dependenciesKind=""/>
      <Unknown index="337" dependencies="" dependenciesKind=""/>
      <Unknown index="338" dependencies="" dependenciesKind=""/>
      <Unknown index="339" dependencies="" dependenciesKind=""/>
      <Unknown index="340" dependencies="" dependenciesKind=""/>
      <Unknown index="341" dependencies="" dependenciesKind=""/>
      <Unknown index="342" dependencies="" dependenciesKind=""/>
      <Unknown index="343" dependencies="" dependenciesKind=""/>
      <Unknown index="344" dependencies="" dependenciesKind=""/>
      <Unknown index="345" dependencies="" dependenciesKind=""/>
      <Unknown index="346" dependencies="" dependenciesKind=""/>
      <Unknown index="347" dependencies="" dependenciesKind=""/>
      <Unknown index="348" dependencies="" dependenciesKind=""/>
      <Unknown index="349" dependencies="" dependenciesKind=""/>
      <Unknown index="350" dependencies="" dependenciesKind=""/>
      <Unknown index="351" dependencies="" dependenciesKind=""/>
      <Unknown index="352" dependencies="" dependenciesKind=""/>
      <Unknown index="353" dependencies="" dependenciesKind=""/>
      <Unknown index="354" dependencies="" dependenciesKind=""/>
      <Unknown index="355" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
