<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ImpedanceDeviceLocked" guid="{d4928e83-97f8-d9c7-dfc7-a489443e403f}" description="ImpedanceDevice preset to device.mode = locked (the contact always engaged), for importers such as OSP libcosim that cannot set Enumerations" generationTool="RotorBlade fmu-build 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ImpedanceDeviceLocked" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m2/s2">
      <BaseUnit m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="DeviceMode">
      <Enumeration>
        <Item name="unlocked" value="1" description="The friction contact never engages: three-body motion"/>
        <Item name="locked" value="2" description="The contact is always engaged: two-body motion while it sticks"/>
        <Item name="switched" value="3" description="The state-switch law of seed Eq. 15 engages and releases the contact"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ExcitationMode">
      <Enumeration>
        <Item name="input" value="1" description="The pitch-horn motion comes from base.displacement and base.velocity"/>
        <Item name="harmonic" value="2" description="Built-in pitch-horn motion excitation.amplitude * sin(2 pi excitation.frequency t)"/>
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
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="device.mode" valueReference="0" description="Friction contact mode: unlocked, locked or switched (state-switch law)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="DeviceMode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="device.actuating_mass" valueReference="1" description="Actuating mass m_a (seed Eq. 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="100" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="device.controlled_mass" valueReference="2" description="Controlled mass m_c, the swashplate's share (seed Eq. 14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="device.k1" valueReference="3" description="Spring k1 from the pitch horn to the controlled mass (swashplate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e10" start="120000"/>
    </ScalarVariable>
    <ScalarVariable name="device.k2" valueReference="4" description="Spring k2 from the pitch horn to the actuating mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e10" start="2200000"/>
    </ScalarVariable>
    <ScalarVariable name="device.c1" valueReference="5" description="Viscous damper c1 beside k1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="device.c2" valueReference="6" description="Viscous damper c2 beside k2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="device.friction_capacity" valueReference="7" description="Friction capacity F_max = mu N of the piezo-clamped contact" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="device.min_dwell" valueReference="8" description="Minimum time between two switches of the state-switch law (anti-chattering)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="device.support_stiffness" valueReference="9" description="Support spring k_s from the controlled mass (swashplate) to the frame, the servo stiffness; rest at swashplate.position = 0 (0: none, the seed's floating swashplate)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1e10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="device.support_damping" valueReference="10" description="Viscous damper c_s beside the support spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.mode" valueReference="11" description="Source of the pitch-horn motion: inputs or built-in harmonic" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ExcitationMode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.amplitude" valueReference="12" description="Amplitude of the built-in harmonic pitch-horn motion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.frequency" valueReference="13" description="Frequency of the built-in harmonic pitch-horn motion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="14" description="Largest internal solver step, independent of the communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="base.displacement" valueReference="15" description="Pitch-horn point displacement w_bl (used when excitation.mode = input)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.velocity" valueReference="16" description="Pitch-horn point velocity dw_bl/dt (used when excitation.mode = input)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.position" valueReference="17" description="Actuating mass position x_a" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.velocity" valueReference="18" description="Actuating mass velocity dx_a/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="swashplate.position" valueReference="19" description="Controlled mass (swashplate) position x_c" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="swashplate.velocity" valueReference="20" description="Controlled mass (swashplate) velocity dx_c/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="device.friction_force" valueReference="21" description="Friction force F_f on the controlled mass (seed Eq. 14)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="device.engaged" valueReference="22" description="Whether the friction contact is engaged" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="device.switch_indicator" valueReference="23" description="State-switch indicator C = x_c' (x_a' - x_c') (seed Eq. 15)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2/s2"/>
    </ScalarVariable>
    <ScalarVariable name="device.force_on_blade" valueReference="24" description="Force of the device's springs and dampers on the pitch horn" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="device.dissipated_energy" valueReference="25" description="Energy dissipated by friction and the viscous dampers since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="device.friction_dissipated_energy" valueReference="26" description="Energy dissipated by friction since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_horn.displacement" valueReference="27" description="Pitch-horn point displacement w_bl the device sees" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_horn.velocity" valueReference="28" description="Pitch-horn point velocity the device sees" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="device.resonance_unlocked" valueReference="29" description="Natural frequency of the swashplate with the contact open, sqrt(k1/m_c)/(2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="device.resonance_locked" valueReference="30" description="Natural frequency with the contact stuck, sqrt((k1+k2)/(m_a+m_c))/(2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="16 17" dependenciesKind="dependent dependent"/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="16 17" dependenciesKind="dependent dependent"/>
      <Unknown index="29" dependencies="16 17" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
