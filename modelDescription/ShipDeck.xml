<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ShipDeck"
  guid="{8e4c2f71-3a9b-4d05-b6e8-1f7a9c2d5e30}"
  description="Deck adapter: a ship's CoG motion in Fossen's conventions (NED, roll/pitch/yaw, body-frame velocities and accelerations, as ShipMotion or a ship model gives them) to the deck motion at the platform's mount in the platform's world frame (z up), the slow motion (mean position, heading, drift) removed by a low-pass reference. Its outputs are BaseMotion's: a drop-in deck for StewartPlatform and StewartController."
  author="stewart-fmu project"
  version="0.1.0"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="ShipDeck"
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
  <DefaultExperiment startTime="0.0" stopTime="600.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="base_p[1]" valueReference="0" causality="output" variability="continuous" description="Mount (base origin O_B) in W, x (forward at the mean heading)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="base_p[2]" valueReference="1" causality="output" variability="continuous" description="Mount (base origin O_B) in W, y (port)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="base_p[3]" valueReference="2" causality="output" variability="continuous" description="Mount (base origin O_B) in W, z (up)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="base_rpy[1]" valueReference="3" causality="output" variability="continuous" description="Deck roll (2.13), R = Rz(yaw) Ry(pitch) Rx(roll) (in W)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="base_rpy[2]" valueReference="4" causality="output" variability="continuous" description="Deck pitch (2.13), R = Rz(yaw) Ry(pitch) Rx(roll) (in W)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="base_rpy[3]" valueReference="5" causality="output" variability="continuous" description="Deck yaw (2.13), R = Rz(yaw) Ry(pitch) Rx(roll) (in W)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="base_v[1]" valueReference="6" causality="output" variability="continuous" description="Deck velocity, W x">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="base_v[2]" valueReference="7" causality="output" variability="continuous" description="Deck velocity, W y">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="base_v[3]" valueReference="8" causality="output" variability="continuous" description="Deck velocity, W z">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="base_w[1]" valueReference="9" causality="output" variability="continuous" description="Deck angular velocity, W x">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="base_w[2]" valueReference="10" causality="output" variability="continuous" description="Deck angular velocity, W y">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="base_w[3]" valueReference="11" causality="output" variability="continuous" description="Deck angular velocity, W z">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="base_q[1]" valueReference="12" causality="output" variability="continuous" description="Deck attitude quaternion, eta (in W)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="base_q[2]" valueReference="13" causality="output" variability="continuous" description="Deck attitude quaternion, eps1 (in W)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="base_q[3]" valueReference="14" causality="output" variability="continuous" description="Deck attitude quaternion, eps2 (in W)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="base_q[4]" valueReference="15" causality="output" variability="continuous" description="Deck attitude quaternion, eps3 (in W)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="base_rpy_rate[1]" valueReference="16" causality="output" variability="continuous" description="Rate of the deck roll angle (in W)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="base_rpy_rate[2]" valueReference="17" causality="output" variability="continuous" description="Rate of the deck pitch angle (in W)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="base_rpy_rate[3]" valueReference="18" causality="output" variability="continuous" description="Rate of the deck yaw angle (in W)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="base_a[1]" valueReference="19" causality="output" variability="continuous" description="Deck acceleration, W x">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="base_a[2]" valueReference="20" causality="output" variability="continuous" description="Deck acceleration, W y">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="base_a[3]" valueReference="21" causality="output" variability="continuous" description="Deck acceleration, W z">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="reference_position_ned[1]" valueReference="22" causality="output" variability="continuous" description="Origin of W: the mount position low-passed, NED north">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="reference_position_ned[2]" valueReference="23" causality="output" variability="continuous" description="Origin of W: the mount position low-passed, NED east">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="reference_position_ned[3]" valueReference="24" causality="output" variability="continuous" description="Origin of W: the mount position low-passed, NED down">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="reference_heading" valueReference="25" causality="output" variability="continuous" description="Heading of W: the ship heading low-passed and unwrapped, from north toward east">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="cog_position_ned[1]" valueReference="26" causality="input" variability="continuous" description="Ship input: Centre of gravity, NED north (mean position plus wave-frequency motion)">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="cog_position_ned[2]" valueReference="27" causality="input" variability="continuous" description="Ship input: Centre of gravity, NED east (mean position plus wave-frequency motion)">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cog_position_ned[3]" valueReference="28" causality="input" variability="continuous" description="Ship input: Centre of gravity, NED down (mean position plus wave-frequency motion)">
      <Real unit="m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="cog_rpy[1]" valueReference="29" causality="input" variability="continuous" description="Ship input: Roll (x forward, positive starboard down); Fossen zyx Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll) from body to NED">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="cog_rpy[2]" valueReference="30" causality="input" variability="continuous" description="Ship input: Pitch (positive bow up); Fossen zyx Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll) from body to NED">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="cog_rpy[3]" valueReference="31" causality="input" variability="continuous" description="Ship input: Yaw, heading from north (positive toward east); Fossen zyx Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll) from body to NED">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="cog_velocity_body[1]" valueReference="32" causality="input" variability="continuous" description="Ship input: Body-frame velocity of the centre of gravity, u (surge, forward) (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="cog_velocity_body[2]" valueReference="33" causality="input" variability="continuous" description="Ship input: Body-frame velocity of the centre of gravity, v (sway, starboard) (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="cog_velocity_body[3]" valueReference="34" causality="input" variability="continuous" description="Ship input: Body-frame velocity of the centre of gravity, w (heave, down) (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="cog_angular_velocity_body[1]" valueReference="35" causality="input" variability="continuous" description="Ship input: Body-frame angular velocity, p (roll rate) (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="cog_angular_velocity_body[2]" valueReference="36" causality="input" variability="continuous" description="Ship input: Body-frame angular velocity, q (pitch rate) (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="cog_angular_velocity_body[3]" valueReference="37" causality="input" variability="continuous" description="Ship input: Body-frame angular velocity, r (yaw rate) (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-10.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="cog_acceleration_body[1]" valueReference="38" causality="input" variability="continuous" description="Ship input: Time derivative of the body-frame velocity (nu_dot, Fossen), forward component (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="m/s2" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="cog_acceleration_body[2]" valueReference="39" causality="input" variability="continuous" description="Ship input: Time derivative of the body-frame velocity (nu_dot, Fossen), starboard component (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="m/s2" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="cog_acceleration_body[3]" valueReference="40" causality="input" variability="continuous" description="Ship input: Time derivative of the body-frame velocity (nu_dot, Fossen), down component (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="m/s2" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="cog_angular_acceleration_body[1]" valueReference="41" causality="input" variability="continuous" description="Ship input: Time derivative of the body-frame angular velocity, dp/dt (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="cog_angular_acceleration_body[2]" valueReference="42" causality="input" variability="continuous" description="Ship input: Time derivative of the body-frame angular velocity, dq/dt (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="cog_angular_acceleration_body[3]" valueReference="43" causality="input" variability="continuous" description="Ship input: Time derivative of the body-frame angular velocity, dr/dt (used when a master sets it and the velocities agree with the pose, see velocity_source)">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="mount_position_body[1]" valueReference="44" causality="parameter" variability="fixed" description="Base origin O_B from the ship's CoG, ship body axes, forward">
      <Real unit="m" start="0.0" min="-500.0" max="500.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="mount_position_body[2]" valueReference="45" causality="parameter" variability="fixed" description="Base origin O_B from the ship's CoG, ship body axes, starboard">
      <Real unit="m" start="0.0" min="-500.0" max="500.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="mount_position_body[3]" valueReference="46" causality="parameter" variability="fixed" description="Base origin O_B from the ship's CoG, ship body axes, down">
      <Real unit="m" start="0.0" min="-500.0" max="500.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="mount_rpy[1]" valueReference="47" causality="parameter" variability="fixed" description="Roll of the platform base on the deck, z-up axes (x forward, y port); yaw pi/2 faces the platform to port">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="mount_rpy[2]" valueReference="48" causality="parameter" variability="fixed" description="Pitch of the platform base on the deck, z-up axes (x forward, y port); yaw pi/2 faces the platform to port">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="mount_rpy[3]" valueReference="49" causality="parameter" variability="fixed" description="Yaw of the platform base on the deck, z-up axes (x forward, y port); yaw pi/2 faces the platform to port">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="slow_motion_period" valueReference="50" causality="parameter" variability="fixed" description="Corner period of the third-order type-2 filter whose output is W: slower motion (drift, a steady voyage, heading changes) is removed with no lasting offset, waves of a tenth of the period pass into W 34 times smaller; 0 holds W at the first pose, otherwise 0.01 to 1e5 s">
      <Real unit="s" start="100.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="velocity_source" valueReference="0" causality="parameter" variability="fixed" description="2 (auto): the velocity and acceleration inputs while a master sets them and they agree with the pose's rate of change, otherwise derived from the pose (a warning, repeated every 60 s while it lasts, when set inputs disagree); 0: the inputs always (the same warning); 1: derived from the pose inputs by second-order backward differences over the last two communication steps">
      <Integer start="2" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="deck_force[1]" valueReference="51" causality="input" variability="continuous" description="Force the platform's legs exert on the deck at the mount (plant output deck_force), W x; 0 = one-way coupling">
      <Real unit="N" start="0.0" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="deck_force[2]" valueReference="52" causality="input" variability="continuous" description="Force the platform's legs exert on the deck at the mount (plant output deck_force), W y; 0 = one-way coupling">
      <Real unit="N" start="0.0" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="deck_force[3]" valueReference="53" causality="input" variability="continuous" description="Force the platform's legs exert on the deck at the mount (plant output deck_force), W z; 0 = one-way coupling">
      <Real unit="N" start="0.0" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="deck_torque[1]" valueReference="54" causality="input" variability="continuous" description="Torque the platform's legs exert on the deck about the mount (plant output deck_torque), W x; 0 = one-way coupling">
      <Real unit="N.m" start="0.0" min="-1e11" max="1e11"/>
    </ScalarVariable>
    <ScalarVariable name="deck_torque[2]" valueReference="55" causality="input" variability="continuous" description="Torque the platform's legs exert on the deck about the mount (plant output deck_torque), W y; 0 = one-way coupling">
      <Real unit="N.m" start="0.0" min="-1e11" max="1e11"/>
    </ScalarVariable>
    <ScalarVariable name="deck_torque[3]" valueReference="56" causality="input" variability="continuous" description="Torque the platform's legs exert on the deck about the mount (plant output deck_torque), W z; 0 = one-way coupling">
      <Real unit="N.m" start="0.0" min="-1e11" max="1e11"/>
    </ScalarVariable>
    <ScalarVariable name="load_force_body[1]" valueReference="57" causality="output" variability="continuous" description="The platform's load on the ship at its CoG, body axes, surge (x forward): the deck force turned into ship axes, for a ship model's external force input">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="load_force_body[2]" valueReference="58" causality="output" variability="continuous" description="The platform's load on the ship at its CoG, body axes, sway (y starboard): the deck force turned into ship axes, for a ship model's external force input">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="load_force_body[3]" valueReference="59" causality="output" variability="continuous" description="The platform's load on the ship at its CoG, body axes, heave (z down): the deck force turned into ship axes, for a ship model's external force input">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="load_moment_body[1]" valueReference="60" causality="output" variability="continuous" description="The platform's load moment on the ship about its CoG, body axes, roll (about x): the deck torque turned into ship axes plus the mount arm times the force">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="load_moment_body[2]" valueReference="61" causality="output" variability="continuous" description="The platform's load moment on the ship about its CoG, body axes, pitch (about y): the deck torque turned into ship axes plus the mount arm times the force">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="load_moment_body[3]" valueReference="62" causality="output" variability="continuous" description="The platform's load moment on the ship about its CoG, body axes, yaw (about z): the deck torque turned into ship axes plus the mount arm times the force">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="slow_motion_start" valueReference="1" causality="parameter" variability="fixed" description="How W starts: 1, moving at the ship's horizontal velocity and turn rate at the first step (a ship under way is followed from the start; a ship in waves starts with its wave velocity of that moment as a slow drift of W); 0, at rest at the first step's pose">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="2" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="3" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="4" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="5" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="6" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="7" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="8" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="9" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="10" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="11" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="12" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="13" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="14" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="15" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="16" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="17" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="18" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="19" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="20" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="21" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="22" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="23" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="24" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="25" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="26" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="59" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="60" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="61" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="62" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="63" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="64" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="2" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="3" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="4" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="5" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="6" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="7" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="8" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="9" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="10" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="11" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="12" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="13" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="14" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="15" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="16" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="17" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="18" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="19" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="20" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="21" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="22" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="23" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="24" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="25" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="26" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="59" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="60" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="61" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="62" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="63" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
      <Unknown index="64" dependencies="27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56 57 58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
