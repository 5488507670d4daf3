<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ShipMotion"
  guid="{5b1e9c3a-8f2d-4e71-a6c4-2d9f0b7e3a58}"
  description="A vessel's wave-frequency motion at its centre of gravity in irregular long-crested seas (JONSWAP) or a regular wave, through RAO tables (default: a generic 80 m offshore vessel computed with Capytaine). Ship conventions of Fossen: NED position, roll/pitch/yaw, body-frame velocities and accelerations. Optionally Froude-scaled. SI units."
  author="stewart-fmu project"
  version="0.1.0"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="ShipMotion"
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
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/><DisplayUnit name="km" factor="0.001"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/><DisplayUnit name="Hz" factor="0.15915494309189535"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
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
  <DefaultExperiment startTime="0.0" stopTime="1200.0" stepSize="0.05"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="cog_position_ned[1]" valueReference="0" causality="output" variability="continuous" description="Centre of gravity, NED north (mean position plus wave-frequency motion), model scale">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="cog_position_ned[2]" valueReference="1" causality="output" variability="continuous" description="Centre of gravity, NED east (mean position plus wave-frequency motion), model scale">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="cog_position_ned[3]" valueReference="2" causality="output" variability="continuous" description="Centre of gravity, NED down (mean position plus wave-frequency motion), model scale">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="cog_rpy[1]" valueReference="3" causality="output" variability="continuous" description="Roll (x forward, positive starboard down); Fossen zyx Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll) from body to NED">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="cog_rpy[2]" valueReference="4" causality="output" variability="continuous" description="Pitch (positive bow up); Fossen zyx Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll) from body to NED">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="cog_rpy[3]" valueReference="5" causality="output" variability="continuous" description="Yaw, heading from north (positive toward east); Fossen zyx Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll) from body to NED">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cog_velocity_body[1]" valueReference="6" causality="output" variability="continuous" description="Body-frame velocity of the centre of gravity, u (surge, forward)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="cog_velocity_body[2]" valueReference="7" causality="output" variability="continuous" description="Body-frame velocity of the centre of gravity, v (sway, starboard)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="cog_velocity_body[3]" valueReference="8" causality="output" variability="continuous" description="Body-frame velocity of the centre of gravity, w (heave, down)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="cog_angular_velocity_body[1]" valueReference="9" causality="output" variability="continuous" description="Body-frame angular velocity, p (roll rate)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="cog_angular_velocity_body[2]" valueReference="10" causality="output" variability="continuous" description="Body-frame angular velocity, q (pitch rate)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="cog_angular_velocity_body[3]" valueReference="11" causality="output" variability="continuous" description="Body-frame angular velocity, r (yaw rate)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="cog_acceleration_body[1]" valueReference="12" causality="output" variability="continuous" description="Time derivative of the body-frame velocity (nu_dot, Fossen), forward component">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="cog_acceleration_body[2]" valueReference="13" causality="output" variability="continuous" description="Time derivative of the body-frame velocity (nu_dot, Fossen), starboard component">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="cog_acceleration_body[3]" valueReference="14" causality="output" variability="continuous" description="Time derivative of the body-frame velocity (nu_dot, Fossen), down component">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="cog_angular_acceleration_body[1]" valueReference="15" causality="output" variability="continuous" description="Time derivative of the body-frame angular velocity, dp/dt">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="cog_angular_acceleration_body[2]" valueReference="16" causality="output" variability="continuous" description="Time derivative of the body-frame angular velocity, dq/dt">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="cog_angular_acceleration_body[3]" valueReference="17" causality="output" variability="continuous" description="Time derivative of the body-frame angular velocity, dr/dt">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="wave_elevation" valueReference="18" causality="output" variability="continuous" description="Wave elevation (up) at the mean position of the centre of gravity, model scale">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="hs" valueReference="19" causality="parameter" variability="fixed" description="Significant wave height Hs of the JONSWAP sea (sea_kind 0), full scale">
      <Real unit="m" start="2.5" min="0.001" max="30.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="tp" valueReference="20" causality="parameter" variability="fixed" description="Peak period Tp of the JONSWAP sea (sea_kind 0), full scale">
      <Real unit="s" start="9.0" min="1.0" max="40.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="gamma" valueReference="21" causality="parameter" variability="fixed" description="JONSWAP peak enhancement factor (1 = Pierson-Moskowitz, 3.3 = North Sea mean)">
      <Real unit="1" start="3.3" min="1.0" max="7.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="wave_amplitude" valueReference="22" causality="parameter" variability="fixed" description="Amplitude of the regular wave (sea_kind 1), full scale">
      <Real unit="m" start="1.0" min="0.001" max="15.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wave_period" valueReference="23" causality="parameter" variability="fixed" description="Period of the regular wave (sea_kind 1), full scale">
      <Real unit="s" start="9.0" min="1.0" max="40.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="wave_heading" valueReference="24" causality="parameter" variability="fixed" description="Direction the waves travel toward, relative to the bow, positive toward starboard: 0 following, pi/2 travelling to starboard (from port), pi head seas">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="mean_position_ned[1]" valueReference="25" causality="parameter" variability="fixed" description="Mean position of the centre of gravity, NED north, full scale">
      <Real unit="m" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="mean_position_ned[2]" valueReference="26" causality="parameter" variability="fixed" description="Mean position of the centre of gravity, NED east, full scale">
      <Real unit="m" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="mean_position_ned[3]" valueReference="27" causality="parameter" variability="fixed" description="Mean position of the centre of gravity, NED down, full scale">
      <Real unit="m" start="0.0" min="-1000000.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="mean_heading" valueReference="28" causality="parameter" variability="fixed" description="Mean heading of the vessel from north, positive toward east">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="froude_scale" valueReference="29" causality="parameter" variability="fixed" description="Froude scale ratio full / model (1 = full scale): lengths / ratio, times / sqrt(ratio), angles unchanged">
      <Real unit="1" start="1.0" min="1.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="ramp_duration" valueReference="30" causality="parameter" variability="fixed" description="The motion grows from rest over this time (a half-cosine ramp; 0 = none), model scale">
      <Real unit="s" start="0.0" min="0.0" max="3600.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="sea_hs" valueReference="31" causality="calculatedParameter" variability="fixed" initial="calculated" description="Significant wave height the wave components carry, 4 sqrt(sum a^2/2), full scale">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="sea_kind" valueReference="0" causality="parameter" variability="fixed" description="Sea: 0 irregular long-crested JONSWAP (hs, tp, gamma), 1 one regular wave (wave_amplitude, wave_period)">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="n_components" valueReference="1" causality="parameter" variability="fixed" description="Number of wave components of the irregular sea, one per equal frequency bin at a random frequency inside it">
      <Integer start="300" min="1" max="10000"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="seed" valueReference="2" causality="parameter" variability="fixed" description="Seed of the random frequencies and phases (ChaCha8): the same seed gives the same sea">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="rao_file" valueReference="0" causality="parameter" variability="fixed" description="RAO table (CSV, format in docs/ship.md, RAO tables): an absolute path, or relative to the working directory; empty = the shipped generic offshore vessel">
      <String start=""/>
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
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="32" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
