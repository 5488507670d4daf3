<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StewartPlatform"
  guid="{6b1f3c2e-8f0a-4d5e-9c47-2a1d5e7b9f01}"
  description="Top platform of a ship-mounted Stewart platform: quaternion Newton-Euler rigid body (3.20) on six force-controlled legs attached to a moving deck (de Faria 2016). SI units, world frame z up."
  author="stewart-fmu project"
  version="0.1.0"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="StewartPlatform"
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
    <ScalarVariable name="p[1]" valueReference="0" causality="output" variability="continuous" description="Top platform reference point O_T, world x (world z up)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="p[2]" valueReference="1" causality="output" variability="continuous" description="Top platform reference point O_T, world y (world z up)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="p[3]" valueReference="2" causality="output" variability="continuous" description="Top platform reference point O_T, world z (world z up)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="q[1]" valueReference="3" causality="output" variability="continuous" description="Top platform attitude quaternion, scalar part eta (2.2)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="q[2]" valueReference="4" causality="output" variability="continuous" description="Top platform attitude quaternion, vector part eps1">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="q[3]" valueReference="5" causality="output" variability="continuous" description="Top platform attitude quaternion, vector part eps2">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="q[4]" valueReference="6" causality="output" variability="continuous" description="Top platform attitude quaternion, vector part eps3">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="v[1]" valueReference="7" causality="output" variability="continuous" description="Velocity of O_T, world x">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="v[2]" valueReference="8" causality="output" variability="continuous" description="Velocity of O_T, world y">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="v[3]" valueReference="9" causality="output" variability="continuous" description="Velocity of O_T, world z">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="w[1]" valueReference="10" causality="output" variability="continuous" description="Angular velocity of the top platform, body x (3.20)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="w[2]" valueReference="11" causality="output" variability="continuous" description="Angular velocity of the top platform, body y (3.20)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="w[3]" valueReference="12" causality="output" variability="continuous" description="Angular velocity of the top platform, body z (3.20)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="rpy[1]" valueReference="13" causality="output" variability="continuous" description="Roll alpha (2.13), R = Rz(yaw) Ry(pitch) Rx(roll)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rpy[2]" valueReference="14" causality="output" variability="continuous" description="Pitch beta (2.13)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rpy[3]" valueReference="15" causality="output" variability="continuous" description="Yaw gamma (2.13)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="leg_length[1]" valueReference="16" causality="output" variability="continuous" description="Length of leg 1, base joint to top joint (3.6)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="leg_length[2]" valueReference="17" causality="output" variability="continuous" description="Length of leg 2, base joint to top joint (3.6)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="leg_length[3]" valueReference="18" causality="output" variability="continuous" description="Length of leg 3, base joint to top joint (3.6)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="leg_length[4]" valueReference="19" causality="output" variability="continuous" description="Length of leg 4, base joint to top joint (3.6)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="leg_length[5]" valueReference="20" causality="output" variability="continuous" description="Length of leg 5, base joint to top joint (3.6)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="leg_length[6]" valueReference="21" causality="output" variability="continuous" description="Length of leg 6, base joint to top joint (3.6)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="leg_rate[1]" valueReference="22" causality="output" variability="continuous" description="Extension rate of leg 1 (3.12)">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="leg_rate[2]" valueReference="23" causality="output" variability="continuous" description="Extension rate of leg 2 (3.12)">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="leg_rate[3]" valueReference="24" causality="output" variability="continuous" description="Extension rate of leg 3 (3.12)">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="leg_rate[4]" valueReference="25" causality="output" variability="continuous" description="Extension rate of leg 4 (3.12)">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="leg_rate[5]" valueReference="26" causality="output" variability="continuous" description="Extension rate of leg 5 (3.12)">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="leg_rate[6]" valueReference="27" causality="output" variability="continuous" description="Extension rate of leg 6 (3.12)">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="leg_force_applied[1]" valueReference="28" causality="output" variability="continuous" description="Actuator force of leg 1 after force limit and lag (positive extends)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="leg_force_applied[2]" valueReference="29" causality="output" variability="continuous" description="Actuator force of leg 2 after force limit and lag (positive extends)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="leg_force_applied[3]" valueReference="30" causality="output" variability="continuous" description="Actuator force of leg 3 after force limit and lag (positive extends)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="leg_force_applied[4]" valueReference="31" causality="output" variability="continuous" description="Actuator force of leg 4 after force limit and lag (positive extends)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="leg_force_applied[5]" valueReference="32" causality="output" variability="continuous" description="Actuator force of leg 5 after force limit and lag (positive extends)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="leg_force_applied[6]" valueReference="33" causality="output" variability="continuous" description="Actuator force of leg 6 after force limit and lag (positive extends)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="leg_force_total[1]" valueReference="34" causality="output" variability="continuous" description="Total axial force of leg 1: actuator plus friction and end stop">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="leg_force_total[2]" valueReference="35" causality="output" variability="continuous" description="Total axial force of leg 2: actuator plus friction and end stop">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="leg_force_total[3]" valueReference="36" causality="output" variability="continuous" description="Total axial force of leg 3: actuator plus friction and end stop">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="leg_force_total[4]" valueReference="37" causality="output" variability="continuous" description="Total axial force of leg 4: actuator plus friction and end stop">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="leg_force_total[5]" valueReference="38" causality="output" variability="continuous" description="Total axial force of leg 5: actuator plus friction and end stop">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="leg_force_total[6]" valueReference="39" causality="output" variability="continuous" description="Total axial force of leg 6: actuator plus friction and end stop">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="p_meas[1]" valueReference="40" causality="output" variability="continuous" description="Measured position of O_T (p plus sensor noise), world x">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="p_meas[2]" valueReference="41" causality="output" variability="continuous" description="Measured position of O_T (p plus sensor noise), world y">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="p_meas[3]" valueReference="42" causality="output" variability="continuous" description="Measured position of O_T (p plus sensor noise), world z">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="q_meas[1]" valueReference="43" causality="output" variability="continuous" description="Measured attitude quaternion (q plus sensor noise, not renormalized), eta">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="q_meas[2]" valueReference="44" causality="output" variability="continuous" description="Measured attitude quaternion, eps1">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="q_meas[3]" valueReference="45" causality="output" variability="continuous" description="Measured attitude quaternion, eps2">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="q_meas[4]" valueReference="46" causality="output" variability="continuous" description="Measured attitude quaternion, eps3">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="v_meas[1]" valueReference="47" causality="output" variability="continuous" description="Measured velocity of O_T (v plus sensor noise), world x">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="v_meas[2]" valueReference="48" causality="output" variability="continuous" description="Measured velocity of O_T (v plus sensor noise), world y">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="v_meas[3]" valueReference="49" causality="output" variability="continuous" description="Measured velocity of O_T (v plus sensor noise), world z">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="w_meas[1]" valueReference="50" causality="output" variability="continuous" description="Measured angular velocity (w plus sensor noise), body x">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="w_meas[2]" valueReference="51" causality="output" variability="continuous" description="Measured angular velocity (w plus sensor noise), body y">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="w_meas[3]" valueReference="52" causality="output" variability="continuous" description="Measured angular velocity (w plus sensor noise), body z">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="jacobian_sigma_min" valueReference="53" causality="output" variability="continuous" description="Smallest singular value of the top Jacobian J_T (3.4); rows mix unit vectors and moment arms in m; near 0 = singular stance">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="jacobian_condition" valueReference="54" causality="output" variability="continuous" description="Condition number of the top Jacobian J_T (3.4)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="leg_force[1]" valueReference="55" causality="input" variability="continuous" description="Commanded actuator force of leg 1 (positive extends the leg); start = the gravity compensation of the default platform at its home stance: the plant run alone holds it for seconds, then tips (constant leg forces are an unstable equilibrium; docs/plant.md, The plant alone)">
      <Real min="-1e+09" max="1e+09" unit="N" start="2.536884109459632"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="leg_force[2]" valueReference="56" causality="input" variability="continuous" description="Commanded actuator force of leg 2 (positive extends the leg); start = the gravity compensation of the default platform at its home stance: the plant run alone holds it for seconds, then tips (constant leg forces are an unstable equilibrium; docs/plant.md, The plant alone)">
      <Real min="-1e+09" max="1e+09" unit="N" start="2.536884109459632"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="leg_force[3]" valueReference="57" causality="input" variability="continuous" description="Commanded actuator force of leg 3 (positive extends the leg); start = the gravity compensation of the default platform at its home stance: the plant run alone holds it for seconds, then tips (constant leg forces are an unstable equilibrium; docs/plant.md, The plant alone)">
      <Real min="-1e+09" max="1e+09" unit="N" start="2.536884109459632"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="leg_force[4]" valueReference="58" causality="input" variability="continuous" description="Commanded actuator force of leg 4 (positive extends the leg); start = the gravity compensation of the default platform at its home stance: the plant run alone holds it for seconds, then tips (constant leg forces are an unstable equilibrium; docs/plant.md, The plant alone)">
      <Real min="-1e+09" max="1e+09" unit="N" start="2.536884109459632"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="leg_force[5]" valueReference="59" causality="input" variability="continuous" description="Commanded actuator force of leg 5 (positive extends the leg); start = the gravity compensation of the default platform at its home stance: the plant run alone holds it for seconds, then tips (constant leg forces are an unstable equilibrium; docs/plant.md, The plant alone)">
      <Real min="-1e+09" max="1e+09" unit="N" start="2.536884109459632"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="leg_force[6]" valueReference="60" causality="input" variability="continuous" description="Commanded actuator force of leg 6 (positive extends the leg); start = the gravity compensation of the default platform at its home stance: the plant run alone holds it for seconds, then tips (constant leg forces are an unstable equilibrium; docs/plant.md, The plant alone)">
      <Real min="-1e+09" max="1e+09" unit="N" start="2.536884109459632"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="base_p[1]" valueReference="61" causality="input" variability="continuous" description="Deck reference point O_B, world x">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="base_p[2]" valueReference="62" causality="input" variability="continuous" description="Deck reference point O_B, world y">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="base_p[3]" valueReference="63" causality="input" variability="continuous" description="Deck reference point O_B, world z">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="base_rpy[1]" valueReference="64" causality="input" variability="continuous" description="Deck roll (2.13)">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="base_rpy[2]" valueReference="65" causality="input" variability="continuous" description="Deck pitch (2.13)">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="base_rpy[3]" valueReference="66" causality="input" variability="continuous" description="Deck yaw (2.13)">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="base_v[1]" valueReference="67" causality="input" variability="continuous" description="Deck velocity of O_B, world x">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="base_v[2]" valueReference="68" causality="input" variability="continuous" description="Deck velocity of O_B, world y">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="base_v[3]" valueReference="69" causality="input" variability="continuous" description="Deck velocity of O_B, world z">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="base_w[1]" valueReference="70" causality="input" variability="continuous" description="Deck angular velocity, world x">
      <Real min="-10000.0" max="10000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="base_w[2]" valueReference="71" causality="input" variability="continuous" description="Deck angular velocity, world y">
      <Real min="-10000.0" max="10000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="base_w[3]" valueReference="72" causality="input" variability="continuous" description="Deck angular velocity, world z">
      <Real min="-10000.0" max="10000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="force_ext[1]" valueReference="73" causality="input" variability="continuous" description="External force on the top platform at O_T, world x (F_ext of 3.20)">
      <Real min="-1e+09" max="1e+09" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="force_ext[2]" valueReference="74" causality="input" variability="continuous" description="External force on the top platform at O_T, world y (F_ext of 3.20)">
      <Real min="-1e+09" max="1e+09" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="force_ext[3]" valueReference="75" causality="input" variability="continuous" description="External force on the top platform at O_T, world z (F_ext of 3.20)">
      <Real min="-1e+09" max="1e+09" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="torque_ext[1]" valueReference="76" causality="input" variability="continuous" description="External torque on the top platform about O_T, body x (tau_ext of 3.20)">
      <Real min="-1e+09" max="1e+09" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="torque_ext[2]" valueReference="77" causality="input" variability="continuous" description="External torque on the top platform about O_T, body y (tau_ext of 3.20)">
      <Real min="-1e+09" max="1e+09" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="torque_ext[3]" valueReference="78" causality="input" variability="continuous" description="External torque on the top platform about O_T, body z (tau_ext of 3.20)">
      <Real min="-1e+09" max="1e+09" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="r_T" valueReference="79" causality="parameter" variability="fixed" description="Radius of the top joint circle (3.1), Table 2: 125 mm">
      <Real unit="m" displayUnit="mm" start="0.125" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="r_B" valueReference="80" causality="parameter" variability="fixed" description="Radius of the base joint circle (3.1), Table 2: 200 mm">
      <Real unit="m" displayUnit="mm" start="0.2" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="phi_T" valueReference="81" causality="parameter" variability="fixed" description="Gap between the joints of a top pair (3.2), Table 2: pi/2">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="2.09"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="phi_B" valueReference="82" causality="parameter" variability="fixed" description="Gap between the joints of a base pair (3.2), Table 2: pi/4">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483" min="0.0" max="2.09"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="m" valueReference="83" causality="parameter" variability="fixed" description="Mass of the top platform, Table 2">
      <Real unit="kg" start="1.36" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="I_xx" valueReference="84" causality="parameter" variability="fixed" description="Inertia of the top platform about its centre of mass, body xx (Table 2)">
      <Real unit="kg.m2" start="0.0001705" min="1e-09" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="I_yy" valueReference="85" causality="parameter" variability="fixed" description="Inertia, body yy (Table 2)">
      <Real unit="kg.m2" start="0.0001705" min="1e-09" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="I_zz" valueReference="86" causality="parameter" variability="fixed" description="Inertia, body zz (Table 2)">
      <Real unit="kg.m2" start="0.0003408" min="1e-09" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="I_xy" valueReference="87" causality="parameter" variability="fixed" description="Inertia product, body xy">
      <Real unit="kg.m2" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="I_xz" valueReference="88" causality="parameter" variability="fixed" description="Inertia product, body xz">
      <Real unit="kg.m2" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="I_yz" valueReference="89" causality="parameter" variability="fixed" description="Inertia product, body yz">
      <Real unit="kg.m2" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="payload_m" valueReference="90" causality="parameter" variability="fixed" description="Payload mass (load condition, section 5.3.2); 0 = none">
      <Real unit="kg" start="0.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="payload_r[1]" valueReference="91" causality="parameter" variability="fixed" description="Payload centre of mass from O_T, body x">
      <Real unit="m" displayUnit="mm" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="payload_r[2]" valueReference="92" causality="parameter" variability="fixed" description="Payload centre of mass from O_T, body y">
      <Real unit="m" displayUnit="mm" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="payload_r[3]" valueReference="93" causality="parameter" variability="fixed" description="Payload centre of mass from O_T, body z">
      <Real unit="m" displayUnit="mm" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="payload_I[1]" valueReference="94" causality="parameter" variability="fixed" description="Payload principal inertia about its own centre of mass, body xx">
      <Real unit="kg.m2" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="payload_I[2]" valueReference="95" causality="parameter" variability="fixed" description="Payload principal inertia about its own centre of mass, body yy">
      <Real unit="kg.m2" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="payload_I[3]" valueReference="96" causality="parameter" variability="fixed" description="Payload principal inertia about its own centre of mass, body zz">
      <Real unit="kg.m2" start="0.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="p0[1]" valueReference="97" causality="parameter" variability="fixed" description="Initial (home) position of O_T, world x; Table 2: [0, 0, 180] mm">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="p0[2]" valueReference="98" causality="parameter" variability="fixed" description="Initial (home) position of O_T, world y; Table 2: [0, 0, 180] mm">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="p0[3]" valueReference="99" causality="parameter" variability="fixed" description="Initial (home) position of O_T, world z; Table 2: [0, 0, 180] mm">
      <Real unit="m" displayUnit="mm" start="0.18" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="rpy0[1]" valueReference="100" causality="parameter" variability="fixed" description="Initial roll">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="rpy0[2]" valueReference="101" causality="parameter" variability="fixed" description="Initial pitch">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="rpy0[3]" valueReference="102" causality="parameter" variability="fixed" description="Initial yaw">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="g" valueReference="103" causality="parameter" variability="fixed" description="Gravity acceleration, acting along world -z; Table 1: 9.85">
      <Real unit="m/s2" start="9.85" min="0.0" max="25.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="actuator_lag" valueReference="104" causality="parameter" variability="fixed" description="Time constant of the actuator force lag; 0 = force follows the command">
      <Real unit="s" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="leg_friction" valueReference="105" causality="parameter" variability="fixed" description="Viscous friction on each leg extension rate; it drags the platform along with the deck">
      <Real unit="N.s/m" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="stroke_min" valueReference="106" causality="parameter" variability="fixed" description="Shortest leg length (lower end stop)">
      <Real unit="m" displayUnit="mm" start="0.14" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="stroke_max" valueReference="107" causality="parameter" variability="fixed" description="Longest leg length (upper end stop)">
      <Real unit="m" displayUnit="mm" start="0.27" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="stop_stiffness" valueReference="108" causality="parameter" variability="fixed" description="End-stop spring stiffness beyond the stroke; 0 = no end stops">
      <Real unit="N/m" start="100000.0" min="0.0" max="1000000000000.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="stop_damping" valueReference="109" causality="parameter" variability="fixed" description="End-stop damping beyond the stroke">
      <Real unit="N.s/m" start="200.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="force_limit" valueReference="110" causality="parameter" variability="fixed" description="Largest actuator force magnitude (saturation)">
      <Real unit="N" start="500.0" min="0.001" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="snr_db" valueReference="111" causality="parameter" variability="fixed" description="Signal-to-noise ratio of the sensor model (section 5.3.3: 60 dB); noise power = signal power / 10^(snr/10)">
      <Real unit="1" start="60.0" min="0.0" max="200.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="signal_rms_p[1]" valueReference="112" causality="parameter" variability="fixed" description="Signal RMS of p, world x, defining its noise power (default: measured on the uncontrolled (5.4) ride)">
      <Real unit="m" displayUnit="mm" start="0.03538" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="signal_rms_p[2]" valueReference="113" causality="parameter" variability="fixed" description="Signal RMS of p, world y, defining its noise power (default: measured on the uncontrolled (5.4) ride)">
      <Real unit="m" displayUnit="mm" start="0.02221" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="signal_rms_p[3]" valueReference="114" causality="parameter" variability="fixed" description="Signal RMS of p, world z, defining its noise power (default: measured on the uncontrolled (5.4) ride)">
      <Real unit="m" displayUnit="mm" start="0.1866" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="signal_rms_q[1]" valueReference="115" causality="parameter" variability="fixed" description="Signal RMS of q, per component, defining its noise power (default: the uncontrolled (5.4) ride)">
      <Real unit="1" start="0.9936" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="signal_rms_q[2]" valueReference="116" causality="parameter" variability="fixed" description="Signal RMS of q, per component, defining its noise power (default: the uncontrolled (5.4) ride)">
      <Real unit="1" start="0.05945" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="signal_rms_q[3]" valueReference="117" causality="parameter" variability="fixed" description="Signal RMS of q, per component, defining its noise power (default: the uncontrolled (5.4) ride)">
      <Real unit="1" start="0.09588" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="signal_rms_q[4]" valueReference="118" causality="parameter" variability="fixed" description="Signal RMS of q, per component, defining its noise power (default: the uncontrolled (5.4) ride)">
      <Real unit="1" start="0.00978" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="signal_rms_v[1]" valueReference="119" causality="parameter" variability="fixed" description="Signal RMS of v, world x (default: the uncontrolled (5.4) ride)">
      <Real unit="m/s" displayUnit="mm/s" start="0.03465" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="signal_rms_v[2]" valueReference="120" causality="parameter" variability="fixed" description="Signal RMS of v, world y (default: the uncontrolled (5.4) ride)">
      <Real unit="m/s" displayUnit="mm/s" start="0.01407" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="signal_rms_v[3]" valueReference="121" causality="parameter" variability="fixed" description="Signal RMS of v, world z (default: the uncontrolled (5.4) ride)">
      <Real unit="m/s" displayUnit="mm/s" start="0.008758" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="signal_rms_w[1]" valueReference="122" causality="parameter" variability="fixed" description="Signal RMS of w, body x (default: the uncontrolled (5.4) ride)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.07388" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="signal_rms_w[2]" valueReference="123" causality="parameter" variability="fixed" description="Signal RMS of w, body y (default: the uncontrolled (5.4) ride)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.186" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="signal_rms_w[3]" valueReference="124" causality="parameter" variability="fixed" description="Signal RMS of w, body z (default: the uncontrolled (5.4) ride)">
      <Real unit="rad/s" displayUnit="deg/s" start="0.02439" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="max_substep" valueReference="125" causality="parameter" variability="fixed" description="Largest internal integration step; the FMU uses a smaller one near an end stop (to resolve its spring) and, with integrator = 1 (RK4), when leg friction or the force lag is stiffer">
      <Real unit="s" start="0.001" min="1e-07" max="1.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="substep" valueReference="126" causality="calculatedParameter" variability="fixed" initial="calculated" description="Internal integration step used away from the end stops (from max_substep and, for RK4, the stiffness of friction and lag)">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="sensor_noise" valueReference="0" causality="parameter" variability="fixed" description="1 = the *_meas outputs carry white Gaussian noise (held over each communication step), 0 = they equal the true values">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="noise_seed" valueReference="1" causality="parameter" variability="fixed" description="Seed of the sensor noise generator: the same seed gives the same noise">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="joint_layout" valueReference="2" causality="parameter" variability="fixed" description="Joint pairing of (3.2): 0 = symmetric pairs centred at i pi/3 (default, docs/dissertation.md, note 16), 1 = as printed (lambda_(i-1) - phi)">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="deck_force[1]" valueReference="127" causality="output" variability="continuous" description="Force the legs exert on the deck at the mount (base origin O_B), world x: minus the sum of the total leg forces along the legs, for two-way coupling with a ship model">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="deck_force[2]" valueReference="128" causality="output" variability="continuous" description="Force the legs exert on the deck at the mount (base origin O_B), world y: minus the sum of the total leg forces along the legs, for two-way coupling with a ship model">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="deck_force[3]" valueReference="129" causality="output" variability="continuous" description="Force the legs exert on the deck at the mount (base origin O_B), world z: minus the sum of the total leg forces along the legs, for two-way coupling with a ship model">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="deck_torque[1]" valueReference="130" causality="output" variability="continuous" description="Torque the legs exert on the deck about the base origin O_B, world x">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="deck_torque[2]" valueReference="131" causality="output" variability="continuous" description="Torque the legs exert on the deck about the base origin O_B, world y">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="deck_torque[3]" valueReference="132" causality="output" variability="continuous" description="Torque the legs exert on the deck about the base origin O_B, world z">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="integrator" valueReference="3" causality="parameter" variability="fixed" description="0 = exponential ETD2RK (default: exact for the stiff leg dampers and the force lag, one substep per 1 ms step), 1 = classical RK4 on substeps short enough for the stiffest passive mode (kept for validation)">
      <Integer start="0" min="0" max="1"/>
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
      <Unknown index="17" dependencies="62 63 64 65 66 67"/>
      <Unknown index="18" dependencies="62 63 64 65 66 67"/>
      <Unknown index="19" dependencies="62 63 64 65 66 67"/>
      <Unknown index="20" dependencies="62 63 64 65 66 67"/>
      <Unknown index="21" dependencies="62 63 64 65 66 67"/>
      <Unknown index="22" dependencies="62 63 64 65 66 67"/>
      <Unknown index="23" dependencies="62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="24" dependencies="62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="25" dependencies="62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="26" dependencies="62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="27" dependencies="62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="28" dependencies="62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="29" dependencies="56"/>
      <Unknown index="30" dependencies="57"/>
      <Unknown index="31" dependencies="58"/>
      <Unknown index="32" dependencies="59"/>
      <Unknown index="33" dependencies="60"/>
      <Unknown index="34" dependencies="61"/>
      <Unknown index="35" dependencies="56 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="36" dependencies="57 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="37" dependencies="58 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="38" dependencies="59 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="39" dependencies="60 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="40" dependencies="61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies="62 63 64 65 66 67"/>
      <Unknown index="55" dependencies="62 63 64 65 66 67"/>
      <Unknown index="131" dependencies="56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="132" dependencies="56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="133" dependencies="56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="134" dependencies="56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="135" dependencies="56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="136" dependencies="56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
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
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="127"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
