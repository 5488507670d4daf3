<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="BaseMotion"
  guid="{0c9d7a4b-3e21-4f86-b5d2-7e8a1c6f4d23}"
  description="Deck (ship) motion disturbing the Stewart platform: a sinusoid per degree of freedom, evaluated analytically, presets (5.4) and (5.5) of de Faria 2016. SI units, world frame z up."
  author="stewart-fmu project"
  version="0.1.0"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="BaseMotion"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/><DisplayUnit name="Hz" factor="0.15915494309189535"/></Unit>
    <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="1/s3"><BaseUnit s="-3"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization and other events"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded calls"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="base_p[1]" valueReference="0" causality="output" variability="continuous" description="Deck reference point O_B, world x">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="base_p[2]" valueReference="1" causality="output" variability="continuous" description="Deck reference point O_B, world y">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="base_p[3]" valueReference="2" causality="output" variability="continuous" description="Deck reference point O_B, world z">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="base_rpy[1]" valueReference="3" causality="output" variability="continuous" description="Deck roll (2.13), R = Rz(yaw) Ry(pitch) Rx(roll)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="base_rpy[2]" valueReference="4" causality="output" variability="continuous" description="Deck pitch (2.13), R = Rz(yaw) Ry(pitch) Rx(roll)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="base_rpy[3]" valueReference="5" causality="output" variability="continuous" description="Deck yaw (2.13), R = Rz(yaw) Ry(pitch) Rx(roll)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="base_v[1]" valueReference="6" causality="output" variability="continuous" description="Deck velocity, world x">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="base_v[2]" valueReference="7" causality="output" variability="continuous" description="Deck velocity, world y">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="base_v[3]" valueReference="8" causality="output" variability="continuous" description="Deck velocity, world z">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="base_w[1]" valueReference="9" causality="output" variability="continuous" description="Deck angular velocity, world x">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="base_w[2]" valueReference="10" causality="output" variability="continuous" description="Deck angular velocity, world y">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="base_w[3]" valueReference="11" causality="output" variability="continuous" description="Deck angular velocity, world z">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="base_q[1]" valueReference="12" causality="output" variability="continuous" description="Deck attitude quaternion, eta">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="base_q[2]" valueReference="13" causality="output" variability="continuous" description="Deck attitude quaternion, eps1">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="base_q[3]" valueReference="14" causality="output" variability="continuous" description="Deck attitude quaternion, eps2">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="base_q[4]" valueReference="15" causality="output" variability="continuous" description="Deck attitude quaternion, eps3">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="base_rpy_rate[1]" valueReference="16" causality="output" variability="continuous" description="Rate of the deck roll angle">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="base_rpy_rate[2]" valueReference="17" causality="output" variability="continuous" description="Rate of the deck pitch angle">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="base_rpy_rate[3]" valueReference="18" causality="output" variability="continuous" description="Rate of the deck yaw angle">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="base_a[1]" valueReference="19" causality="output" variability="continuous" description="Deck acceleration, world x">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="base_a[2]" valueReference="20" causality="output" variability="continuous" description="Deck acceleration, world y">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="base_a[3]" valueReference="21" causality="output" variability="continuous" description="Deck acceleration, world z">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="amplitude_p[1]" valueReference="22" causality="parameter" variability="fixed" description="Amplitude of the x translation (preset 0); start = (5.4)">
      <Real unit="m" displayUnit="mm" start="0.006" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="amplitude_p[2]" valueReference="23" causality="parameter" variability="fixed" description="Amplitude of the y translation (preset 0); start = (5.4)">
      <Real unit="m" displayUnit="mm" start="0.003" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="amplitude_p[3]" valueReference="24" causality="parameter" variability="fixed" description="Amplitude of the z translation (preset 0); start = (5.4)">
      <Real unit="m" displayUnit="mm" start="0.015" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="amplitude_rpy[1]" valueReference="25" causality="parameter" variability="fixed" description="Amplitude of the roll angle (preset 0); start = (5.4)">
      <Real unit="rad" displayUnit="deg" start="0.13962634015954636" min="0.0" max="1.5"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="amplitude_rpy[2]" valueReference="26" causality="parameter" variability="fixed" description="Amplitude of the pitch angle (preset 0); start = (5.4)">
      <Real unit="rad" displayUnit="deg" start="0.20943951023931953" min="0.0" max="1.5"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="amplitude_rpy[3]" valueReference="27" causality="parameter" variability="fixed" description="Amplitude of the yaw angle (preset 0); start = (5.4)">
      <Real unit="rad" displayUnit="deg" start="0.017453292519943295" min="0.0" max="1.5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="frequency_p[1]" valueReference="28" causality="parameter" variability="fixed" description="Angular frequency of the x translation (preset 0)">
      <Real unit="rad/s" displayUnit="Hz" start="0.6283185307179586" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="frequency_p[2]" valueReference="29" causality="parameter" variability="fixed" description="Angular frequency of the y translation (preset 0)">
      <Real unit="rad/s" displayUnit="Hz" start="0.06283185307179587" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="frequency_p[3]" valueReference="30" causality="parameter" variability="fixed" description="Angular frequency of the z translation (preset 0)">
      <Real unit="rad/s" displayUnit="Hz" start="0.6283185307179586" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="frequency_rpy[1]" valueReference="31" causality="parameter" variability="fixed" description="Angular frequency of the roll angle (preset 0)">
      <Real unit="rad/s" displayUnit="Hz" start="0.7539822368615503" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="frequency_rpy[2]" valueReference="32" causality="parameter" variability="fixed" description="Angular frequency of the pitch angle (preset 0)">
      <Real unit="rad/s" displayUnit="Hz" start="1.2566370614359172" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="frequency_rpy[3]" valueReference="33" causality="parameter" variability="fixed" description="Angular frequency of the yaw angle (preset 0)">
      <Real unit="rad/s" displayUnit="Hz" start="0.37699111843077515" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="phase_p[1]" valueReference="34" causality="parameter" variability="fixed" description="Phase of the x translation (preset 0)">
      <Real unit="rad" displayUnit="deg" start="2.855993321445266" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="phase_p[2]" valueReference="35" causality="parameter" variability="fixed" description="Phase of the y translation (preset 0)">
      <Real unit="rad" displayUnit="deg" start="1.0471975511965976" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="phase_p[3]" valueReference="36" causality="parameter" variability="fixed" description="Phase of the z translation (preset 0)">
      <Real unit="rad" displayUnit="deg" start="-0.7853981633974483" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="phase_rpy[1]" valueReference="37" causality="parameter" variability="fixed" description="Phase of the roll angle (preset 0)">
      <Real unit="rad" displayUnit="deg" start="-0.39269908169872414" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="phase_rpy[2]" valueReference="38" causality="parameter" variability="fixed" description="Phase of the pitch angle (preset 0)">
      <Real unit="rad" displayUnit="deg" start="-0.6283185307179586" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="phase_rpy[3]" valueReference="39" causality="parameter" variability="fixed" description="Phase of the yaw angle (preset 0)">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="offset_p[1]" valueReference="40" causality="parameter" variability="fixed" description="Constant offset of the deck x position (every preset)">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="offset_p[2]" valueReference="41" causality="parameter" variability="fixed" description="Constant offset of the deck y position (every preset)">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="offset_p[3]" valueReference="42" causality="parameter" variability="fixed" description="Constant offset of the deck z position (every preset)">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="offset_rpy[1]" valueReference="43" causality="parameter" variability="fixed" description="Constant offset of the deck roll angle (every preset)">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="offset_rpy[2]" valueReference="44" causality="parameter" variability="fixed" description="Constant offset of the deck pitch angle (every preset)">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="offset_rpy[3]" valueReference="45" causality="parameter" variability="fixed" description="Constant offset of the deck yaw angle (every preset)">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="preset" valueReference="0" causality="parameter" variability="fixed" description="Deck motion: 0 = the amplitude/frequency/phase parameters, 1 = eq. (5.4) of section 5.3.1, 2 = eq. (5.5) of Remark 5.1 (all at 0.2 Hz)">
      <Integer start="1" min="0" max="2"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="burst_factor" valueReference="46" causality="parameter" variability="fixed" description="A stretch of the run in which the oscillating motion is this many times its own (a swell that grows and falls back): 1 (default) none">
      <Real unit="1" start="1.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="burst_start" valueReference="47" causality="parameter" variability="fixed" description="Time the burst starts rising">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="burst_end" valueReference="48" causality="parameter" variability="fixed" description="Time the burst starts falling back (at least burst_start + burst_ramp)">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="burst_ramp" valueReference="49" causality="parameter" variability="fixed" description="Duration of the burst's rise and of its fall, a quintic smoothstep (velocity and acceleration continuous)">
      <Real unit="s" start="1.0" min="0.001" max="1000000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
