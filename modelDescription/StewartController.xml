<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StewartController"
  guid="{3f7a9c1d-52e4-4b8a-a0d6-9e2c7b1f5a34}"
  description="Controller of the ship-mounted Stewart platform (de Faria 2016, chapter 4): resonant LMI translation (Theorem 4.1), L2-gain plus resonant LMI rotation (Theorems 4.2, 4.3), or the inverse dynamics controller; gains synthesized with Clarabel at initialization. Discrete, at its communication step. SI units, world frame z up."
  author="stewart-fmu project"
  version="0.1.0"
  generationTool="hand-written"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="StewartController"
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
    <ScalarVariable name="leg_force[1]" valueReference="0" causality="output" variability="continuous" description="Commanded force of leg 1 (positive extends), from (4.83) through the Jacobian of the stance the measurement is moved forward to by its age (the time since the master last set p, v, q or w: one step when a Jacobi master reads this before it sets them)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="leg_force[2]" valueReference="1" causality="output" variability="continuous" description="Commanded force of leg 2 (positive extends), from (4.83) through the Jacobian of the stance the measurement is moved forward to by its age (the time since the master last set p, v, q or w: one step when a Jacobi master reads this before it sets them)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="leg_force[3]" valueReference="2" causality="output" variability="continuous" description="Commanded force of leg 3 (positive extends), from (4.83) through the Jacobian of the stance the measurement is moved forward to by its age (the time since the master last set p, v, q or w: one step when a Jacobi master reads this before it sets them)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="leg_force[4]" valueReference="3" causality="output" variability="continuous" description="Commanded force of leg 4 (positive extends), from (4.83) through the Jacobian of the stance the measurement is moved forward to by its age (the time since the master last set p, v, q or w: one step when a Jacobi master reads this before it sets them)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="leg_force[5]" valueReference="4" causality="output" variability="continuous" description="Commanded force of leg 5 (positive extends), from (4.83) through the Jacobian of the stance the measurement is moved forward to by its age (the time since the master last set p, v, q or w: one step when a Jacobi master reads this before it sets them)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="leg_force[6]" valueReference="5" causality="output" variability="continuous" description="Commanded force of leg 6 (positive extends), from (4.83) through the Jacobian of the stance the measurement is moved forward to by its age (the time since the master last set p, v, q or w: one step when a Jacobi master reads this before it sets them)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="control_force[1]" valueReference="6" causality="output" variability="continuous" description="Translational control force u_F + m g, world x">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="control_force[2]" valueReference="7" causality="output" variability="continuous" description="Translational control force u_F + m g, world y">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="control_force[3]" valueReference="8" causality="output" variability="continuous" description="Translational control force u_F + m g, world z">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="control_torque[1]" valueReference="9" causality="output" variability="continuous" description="Rotational control torque u_tau (4.82), body x">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="control_torque[2]" valueReference="10" causality="output" variability="continuous" description="Rotational control torque u_tau (4.82), body y">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="control_torque[3]" valueReference="11" causality="output" variability="continuous" description="Rotational control torque u_tau (4.82), body z">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="position_error[1]" valueReference="12" causality="output" variability="continuous" description="Position error p - p_ref, world x">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="position_error[2]" valueReference="13" causality="output" variability="continuous" description="Position error p - p_ref, world y">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="position_error[3]" valueReference="14" causality="output" variability="continuous" description="Position error p - p_ref, world z">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="attitude_error[1]" valueReference="15" causality="output" variability="continuous" description="Vector part eps1 of the error quaternion q_ref^* q (2.15)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="attitude_error[2]" valueReference="16" causality="output" variability="continuous" description="Vector part eps2 of the error quaternion q_ref^* q (2.15)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="attitude_error[3]" valueReference="17" causality="output" variability="continuous" description="Vector part eps3 of the error quaternion q_ref^* q (2.15)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="p[1]" valueReference="18" causality="input" variability="continuous" description="Measured position of O_T, world x (plant output p)">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="p[2]" valueReference="19" causality="input" variability="continuous" description="Measured position of O_T, world y (plant output p)">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="p[3]" valueReference="20" causality="input" variability="continuous" description="Measured position of O_T, world z (plant output p)">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.18"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="q[1]" valueReference="21" causality="input" variability="continuous" description="Measured attitude quaternion, eta (plant output q)">
      <Real min="-2.0" max="2.0" unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="q[2]" valueReference="22" causality="input" variability="continuous" description="Measured attitude quaternion, eps1">
      <Real min="-2.0" max="2.0" unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="q[3]" valueReference="23" causality="input" variability="continuous" description="Measured attitude quaternion, eps2">
      <Real min="-2.0" max="2.0" unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="q[4]" valueReference="24" causality="input" variability="continuous" description="Measured attitude quaternion, eps3">
      <Real min="-2.0" max="2.0" unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="v[1]" valueReference="25" causality="input" variability="continuous" description="Measured velocity of O_T, world x">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="v[2]" valueReference="26" causality="input" variability="continuous" description="Measured velocity of O_T, world y">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="v[3]" valueReference="27" causality="input" variability="continuous" description="Measured velocity of O_T, world z">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="w[1]" valueReference="28" causality="input" variability="continuous" description="Measured angular velocity, body x">
      <Real min="-10000.0" max="10000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="w[2]" valueReference="29" causality="input" variability="continuous" description="Measured angular velocity, body y">
      <Real min="-10000.0" max="10000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="w[3]" valueReference="30" causality="input" variability="continuous" description="Measured angular velocity, body z">
      <Real min="-10000.0" max="10000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="base_p[1]" valueReference="31" causality="input" variability="continuous" description="Deck position, world x (BaseMotion output), for the Jacobian">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="base_p[2]" valueReference="32" causality="input" variability="continuous" description="Deck position, world y (BaseMotion output), for the Jacobian">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="base_p[3]" valueReference="33" causality="input" variability="continuous" description="Deck position, world z (BaseMotion output), for the Jacobian">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="base_rpy[1]" valueReference="34" causality="input" variability="continuous" description="Deck roll (2.13)">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="base_rpy[2]" valueReference="35" causality="input" variability="continuous" description="Deck pitch (2.13)">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="base_rpy[3]" valueReference="36" causality="input" variability="continuous" description="Deck yaw (2.13)">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="p_ref[1]" valueReference="37" causality="input" variability="continuous" description="Reference position of O_T, world x; default the home stance">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="p_ref[2]" valueReference="38" causality="input" variability="continuous" description="Reference position of O_T, world y; default the home stance">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="p_ref[3]" valueReference="39" causality="input" variability="continuous" description="Reference position of O_T, world z; default the home stance">
      <Real min="-1000.0" max="1000.0" unit="m" displayUnit="mm" start="0.18"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="rpy_ref[1]" valueReference="40" causality="input" variability="continuous" description="Reference roll">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="rpy_ref[2]" valueReference="41" causality="input" variability="continuous" description="Reference pitch">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="rpy_ref[3]" valueReference="42" causality="input" variability="continuous" description="Reference yaw">
      <Real min="-1000.0" max="1000.0" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="m" valueReference="43" causality="parameter" variability="fixed" description="Nominal platform mass of the design and of gravity compensation">
      <Real unit="kg" start="1.36" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="I_xx" valueReference="44" causality="parameter" variability="fixed" description="Nominal principal inertia xx of the design">
      <Real unit="kg.m2" start="0.0001705" min="1e-09" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="I_yy" valueReference="45" causality="parameter" variability="fixed" description="Nominal principal inertia yy of the design">
      <Real unit="kg.m2" start="0.0001705" min="1e-09" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="I_zz" valueReference="46" causality="parameter" variability="fixed" description="Nominal principal inertia zz of the design">
      <Real unit="kg.m2" start="0.0003408" min="1e-09" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="g" valueReference="47" causality="parameter" variability="fixed" description="Gravity acceleration of the gravity compensation">
      <Real unit="m/s2" start="9.85" min="0.0" max="25.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="r_T" valueReference="48" causality="parameter" variability="fixed" description="Top joint radius of the controller Jacobian (3.1)">
      <Real unit="m" displayUnit="mm" start="0.125" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="r_B" valueReference="49" causality="parameter" variability="fixed" description="Base joint radius of the controller Jacobian (3.1)">
      <Real unit="m" displayUnit="mm" start="0.2" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="phi_T" valueReference="50" causality="parameter" variability="fixed" description="Top pair gap (3.2)">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="2.09"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="phi_B" valueReference="51" causality="parameter" variability="fixed" description="Base pair gap (3.2)">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483" min="0.0" max="2.09"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="design_friction" valueReference="52" causality="parameter" variability="fixed" description="Nominal leg friction of the design model. Positive (default 50, the plant default): the design that parameter design selects around it (the robust design over the envelope, or the friction-aware one). 0: the dissertation exact design (ideal actuators, Table 3), whatever design says">
      <Real unit="N.s/m" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="sigma_r" valueReference="53" causality="parameter" variability="fixed" description="Fundamental resonant frequency to reject (Table 3: 0.4 pi rad/s = 0.2 Hz)">
      <Real unit="rad/s" displayUnit="Hz" start="1.2566370614359172" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="trans_radius" valueReference="54" causality="parameter" variability="fixed" description="Translational disk radius r (Table 3)">
      <Real unit="1/s" start="7.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="trans_centre" valueReference="55" causality="parameter" variability="fixed" description="Translational disk centre -c (Table 3)">
      <Real unit="1/s" start="7.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="trans_xi" valueReference="56" causality="parameter" variability="fixed" description="Translational half-plane Re &lt; -xi (Table 3)">
      <Real unit="1/s" start="1.4" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="rot_radius" valueReference="57" causality="parameter" variability="fixed" description="Rotational disk radius (Table 3)">
      <Real unit="1/s" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="rot_centre" valueReference="58" causality="parameter" variability="fixed" description="Rotational disk centre (Table 3)">
      <Real unit="1/s" start="10.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="rot_xi" valueReference="59" causality="parameter" variability="fixed" description="Rotational half-plane (Table 3)">
      <Real unit="1/s" start="1.2" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="rho" valueReference="60" causality="parameter" variability="fixed" description="First L2 constant rho (Table 3)">
      <Real unit="1" start="20.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="l2_a" valueReference="61" causality="parameter" variability="fixed" description="Second L2 constant a (Table 3)">
      <Real unit="1" start="13.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="b1" valueReference="62" causality="parameter" variability="fixed" description="Third L2 constant b1 (Table 3)">
      <Real unit="1" start="11.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="b2" valueReference="63" causality="parameter" variability="fixed" description="Fourth L2 constant b2 (Table 3)">
      <Real unit="1" start="12.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="nu" valueReference="64" causality="parameter" variability="fixed" description="L2 gain goal nu (Table 3)">
      <Real unit="1" start="35.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="rho1" valueReference="65" causality="parameter" variability="fixed" description="Attitude weight rho1 of (4.37), not in Table 3 (docs/dissertation.md, note 11)">
      <Real unit="1" start="1.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="rho2" valueReference="66" causality="parameter" variability="fixed" description="Rate weight rho2 of (4.37), not in Table 3 (docs/dissertation.md, note 11)">
      <Real unit="1" start="1.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="Kp" valueReference="67" causality="parameter" variability="fixed" description="IDC proportional gain (Table 4: 250; Table 5: 5500)">
      <Real unit="1/s2" start="250.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="Kd" valueReference="68" causality="parameter" variability="fixed" description="IDC derivative gain (Table 4: 50; Table 5: 75)">
      <Real unit="1/s" start="50.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="Ki" valueReference="69" causality="parameter" variability="fixed" description="IDC integral gain (Table 4: 10; Table 5: 30)">
      <Real unit="1/s3" start="10.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="mu" valueReference="70" causality="calculatedParameter" variability="fixed" initial="calculated" description="Achieved H-infinity bound mu of the translational design (4.12), largest over the axes; for the robust design (whose LMIs bound the gain instead) the H-infinity norm of its nominal closed loop from F_ext to the state, computed by a frequency sweep">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="slowest_pole" valueReference="71" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest real part of the closed-loop design poles">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="solve_time" valueReference="72" causality="calculatedParameter" variability="fixed" initial="calculated" description="Time Clarabel took for all syntheses">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed" description="0 = proposed controller (4.13, 4.82), 1 = inverse dynamics controller (4.84-4.88), 2 = gravity compensation through the current Jacobian only">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="n_harmonics" valueReference="1" causality="parameter" variability="fixed" description="Number of resonant frequencies per axis: k sigma_r for k = 1..n (Table 3: 2). With more than 2 the friction-aware design holds from 0.75 to 1.5 times design_friction, not down to 0.5 times, and the robust design is certified for a shorter envelope_lag (3: 10 ms, 4: 5 ms; initialization refuses the default 20 ms). At most 4. A cold initialization (scripts/initialization_times.py, 2 cores) takes about 0.1, 0.3 and 1.0 s for n = 2, 3, 4 with the robust design, 0.3 and 22 s for n = 2 and 4 with the friction-aware one; every design is limited to 120 s">
      <Integer start="2" min="0" max="4"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="joint_layout" valueReference="2" causality="parameter" variability="fixed" description="Joint pairing of (3.2): 0 symmetric (default), 1 as printed">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="design_scaling" valueReference="3" causality="parameter" variability="fixed" description="1 (default) = the pole regions and L2 constants are given for the dissertation's platform (Table 2) and scaled to this one by Froude similarity (length r_B/0.2 m, inertia max eig(I)/3.408e-4 kg m2; docs/scenarios.md, One platform description); 0 = used as given">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="leg_length[1]" valueReference="73" causality="input" variability="continuous" description="Measured length of leg 1 (plant output leg_length), checked once against the controller's own geometry at the received pose; 0 = not connected">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="leg_length[2]" valueReference="74" causality="input" variability="continuous" description="Measured length of leg 2 (plant output leg_length), checked once against the controller's own geometry at the received pose; 0 = not connected">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="leg_length[3]" valueReference="75" causality="input" variability="continuous" description="Measured length of leg 3 (plant output leg_length), checked once against the controller's own geometry at the received pose; 0 = not connected">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="leg_length[4]" valueReference="76" causality="input" variability="continuous" description="Measured length of leg 4 (plant output leg_length), checked once against the controller's own geometry at the received pose; 0 = not connected">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="leg_length[5]" valueReference="77" causality="input" variability="continuous" description="Measured length of leg 5 (plant output leg_length), checked once against the controller's own geometry at the received pose; 0 = not connected">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="leg_length[6]" valueReference="78" causality="input" variability="continuous" description="Measured length of leg 6 (plant output leg_length), checked once against the controller's own geometry at the received pose; 0 = not connected">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="design_cache_dir" valueReference="0" causality="parameter" variability="fixed" description="An existing directory that keeps solved designs for other processes (one JSON file per design, bit-exact): a sweep on many workers solves each design once. Empty (default): designs are kept in this process only">
      <String start=""/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="design_source" valueReference="4" causality="calculatedParameter" variability="fixed" initial="calculated" description="Where the design came from: 0 solved here, 1 this process's memory, 2 design_cache_dir, 3 the FMU state restored (-1 before initialization, and for modes without a design)">
      <Integer/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="force_limit" valueReference="79" causality="parameter" variability="fixed" description="Largest leg force the controller commands, each leg, either sign (the plant's force_limit; set both from the scenario's [platform] table). A wrench whose leg forces J^-T w would exceed it is allocated within the bounds by a small QP (least wrench error), and the controller's integral and resonant states hold while it is">
      <Real unit="N" start="500.0" min="0.001" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="communication_step" valueReference="80" causality="parameter" variability="fixed" description="Communication step the design is certified for: initialization refuses a step at which the loop, sampled with the forces held over each step, is not stable under both ordered (Gauss-Seidel) and Jacobi exchange; a doStep of another size is certified when it comes, and refused if it cannot be">
      <Real unit="s" start="0.001" min="1e-06" max="10.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="sampled_radius_ordered" valueReference="81" causality="calculatedParameter" variability="fixed" initial="calculated" description="Spectral radius of the loop sampled at communication_step with ordered exchange, largest over the six axes and the plants certified (the design point; for the robust design every corner of the envelope, lag included) (stable below 1; 0 for modes without a design)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="sampled_radius_jacobi" valueReference="82" causality="calculatedParameter" variability="fixed" initial="calculated" description="The same with Jacobi exchange (the command one step behind the measurement)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="stroke_min" valueReference="83" causality="parameter" variability="fixed" description="Shortest leg length (the plant's lower end stop; the scenario's [platform] table sets both): the reference governor keeps every leg at least stroke_margin above it">
      <Real unit="m" displayUnit="mm" start="0.14" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="stroke_max" valueReference="84" causality="parameter" variability="fixed" description="Longest leg length (the plant's upper end stop): the reference governor keeps every leg at least stroke_margin below it">
      <Real unit="m" displayUnit="mm" start="0.27" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="stroke_margin" valueReference="85" causality="parameter" variability="fixed" description="Distance the reference governor keeps each leg from its end stops: room for the tracking error. When holding the reference would bring a leg closer, the reference moves toward the stance that rides with the deck">
      <Real unit="m" displayUnit="mm" start="0.003" min="0.0" max="50.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="recovery_rate" valueReference="86" causality="parameter" variability="fixed" description="Largest rate at which the reference governor's share returns to 1 when the deck motion falls back (it drops at once when the deck demands)">
      <Real unit="1/s" start="0.2" min="1e-06" max="1000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="reference_share" valueReference="87" causality="output" variability="continuous" description="The reference governor's share: 1 = the loop holds the user's reference (p_ref, rpy_ref); below 1 the deck moves beyond what the stroke compensates and the reference is that share of the way from riding with the deck">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="design" valueReference="5" causality="parameter" variability="fixed" description="The synthesis for a positive design_friction. 0 (default): the robust design, one gain per axis for the whole envelope (envelope_*) by multi-model LMIs with a common Lyapunov matrix, certified on the sampled loop at every corner of the envelope under both exchanges (docs/controller.md, The robust design). 1: the friction-aware design, reduced models robust to +-50 % of design_friction (the default before the robust design)">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="envelope_friction_min" valueReference="88" causality="parameter" variability="fixed" description="Lowest leg friction the robust design holds for, as a share of design_friction (default 0.2: 10 N s/m on the lab platform)">
      <Real unit="1" start="0.2" min="1e-06" max="1.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="envelope_friction_max" valueReference="89" causality="parameter" variability="fixed" description="Highest leg friction the robust design holds for, as a share of design_friction (default 3: 150 N s/m on the lab platform)">
      <Real unit="1" start="3.0" min="1.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="envelope_payload_m" valueReference="90" causality="parameter" variability="fixed" description="Heaviest payload the robust design holds for (the plant's payload_m), on top of the nominal mass m">
      <Real unit="kg" start="4.0" min="0.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="envelope_payload_rh" valueReference="91" causality="parameter" variability="fixed" description="Farthest the payload's centre of mass may be from the platform's z axis (the horizontal part of the plant's payload_r; 5.3.2: 20 mm)">
      <Real unit="m" displayUnit="mm" start="0.02" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="envelope_payload_rz" valueReference="94" causality="parameter" variability="fixed" description="Farthest the payload's centre of mass may be above or below the platform's centre (payload_r[3]; 5.3.2: 30 mm)">
      <Real unit="m" displayUnit="mm" start="0.03" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="envelope_payload_I" valueReference="92" causality="parameter" variability="fixed" description="Largest principal inertia of the payload about its own centre of mass (the plant's payload_I)">
      <Real unit="kg.m2" start="0.0003" min="0.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="envelope_lag" valueReference="93" causality="parameter" variability="fixed" description="Longest actuator force lag the robust design is certified for (the plant's actuator_lag): the sampled loop is checked with no lag and with this one at every corner of the envelope">
      <Real unit="s" displayUnit="ms" start="0.02" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="base_v[1]" valueReference="95" causality="input" variability="continuous" description="Deck velocity of O_B, world x (BaseMotion or ShipDeck output, as a motion reference unit on the deck gives it), for the deck-motion feedforward">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="base_v[2]" valueReference="96" causality="input" variability="continuous" description="Deck velocity of O_B, world y (BaseMotion or ShipDeck output, as a motion reference unit on the deck gives it), for the deck-motion feedforward">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="base_v[3]" valueReference="97" causality="input" variability="continuous" description="Deck velocity of O_B, world z (BaseMotion or ShipDeck output, as a motion reference unit on the deck gives it), for the deck-motion feedforward">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="base_w[1]" valueReference="98" causality="input" variability="continuous" description="Deck angular velocity, world x, for the deck-motion feedforward">
      <Real min="-1000.0" max="1000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="base_w[2]" valueReference="99" causality="input" variability="continuous" description="Deck angular velocity, world y, for the deck-motion feedforward">
      <Real min="-1000.0" max="1000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="base_w[3]" valueReference="100" causality="input" variability="continuous" description="Deck angular velocity, world z, for the deck-motion feedforward">
      <Real min="-1000.0" max="1000.0" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="feedforward" valueReference="6" causality="parameter" variability="fixed" description="Deck-motion feedforward (modes 0 and 1): 1 (default) each leg gets the friction estimate (friction_estimate, see friction_estimation) times the extension rate the deck's motion alone gives it (J_B [base_v; base_w]), which cancels the friction force the deck drives into the platform through the leg; 0 off">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="feedforward_friction" valueReference="101" causality="parameter" variability="fixed" description="Leg friction the feedforward cancels without the online estimate, and the estimate's start with it (the plant's leg_friction; the scenario's [platform] table sets both)">
      <Real unit="N.s/m" start="50.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="leg_rate[1]" valueReference="102" causality="input" variability="continuous" description="Extension rate of leg 1 (the actuator's own rate sensor; the plant's leg_rate), for the friction estimate">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="leg_rate[2]" valueReference="103" causality="input" variability="continuous" description="Extension rate of leg 2 (the actuator's own rate sensor; the plant's leg_rate), for the friction estimate">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="leg_rate[3]" valueReference="104" causality="input" variability="continuous" description="Extension rate of leg 3 (the actuator's own rate sensor; the plant's leg_rate), for the friction estimate">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="leg_rate[4]" valueReference="105" causality="input" variability="continuous" description="Extension rate of leg 4 (the actuator's own rate sensor; the plant's leg_rate), for the friction estimate">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="leg_rate[5]" valueReference="106" causality="input" variability="continuous" description="Extension rate of leg 5 (the actuator's own rate sensor; the plant's leg_rate), for the friction estimate">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="leg_rate[6]" valueReference="107" causality="input" variability="continuous" description="Extension rate of leg 6 (the actuator's own rate sensor; the plant's leg_rate), for the friction estimate">
      <Real min="-1000.0" max="1000.0" unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="leg_force_applied[1]" valueReference="108" causality="input" variability="continuous" description="Actuator force of leg 1 after its force limit and lag (the plant's leg_force_applied), for the friction estimate; all six and leg_force_total at 0: not wired, nothing is learned">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="leg_force_applied[2]" valueReference="109" causality="input" variability="continuous" description="Actuator force of leg 2 after its force limit and lag (the plant's leg_force_applied), for the friction estimate; all six and leg_force_total at 0: not wired, nothing is learned">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="leg_force_applied[3]" valueReference="110" causality="input" variability="continuous" description="Actuator force of leg 3 after its force limit and lag (the plant's leg_force_applied), for the friction estimate; all six and leg_force_total at 0: not wired, nothing is learned">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="leg_force_applied[4]" valueReference="111" causality="input" variability="continuous" description="Actuator force of leg 4 after its force limit and lag (the plant's leg_force_applied), for the friction estimate; all six and leg_force_total at 0: not wired, nothing is learned">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="leg_force_applied[5]" valueReference="112" causality="input" variability="continuous" description="Actuator force of leg 5 after its force limit and lag (the plant's leg_force_applied), for the friction estimate; all six and leg_force_total at 0: not wired, nothing is learned">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="leg_force_applied[6]" valueReference="113" causality="input" variability="continuous" description="Actuator force of leg 6 after its force limit and lag (the plant's leg_force_applied), for the friction estimate; all six and leg_force_total at 0: not wired, nothing is learned">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="leg_force_total[1]" valueReference="114" causality="input" variability="continuous" description="Axial force leg 1 puts on the platform, actuator plus friction and end stop (a load cell at the rod end; the plant's leg_force_total), for the friction estimate">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="leg_force_total[2]" valueReference="115" causality="input" variability="continuous" description="Axial force leg 2 puts on the platform, actuator plus friction and end stop (a load cell at the rod end; the plant's leg_force_total), for the friction estimate">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="leg_force_total[3]" valueReference="116" causality="input" variability="continuous" description="Axial force leg 3 puts on the platform, actuator plus friction and end stop (a load cell at the rod end; the plant's leg_force_total), for the friction estimate">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="leg_force_total[4]" valueReference="117" causality="input" variability="continuous" description="Axial force leg 4 puts on the platform, actuator plus friction and end stop (a load cell at the rod end; the plant's leg_force_total), for the friction estimate">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="leg_force_total[5]" valueReference="118" causality="input" variability="continuous" description="Axial force leg 5 puts on the platform, actuator plus friction and end stop (a load cell at the rod end; the plant's leg_force_total), for the friction estimate">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="leg_force_total[6]" valueReference="119" causality="input" variability="continuous" description="Axial force leg 6 puts on the platform, actuator plus friction and end stop (a load cell at the rod end; the plant's leg_force_total), for the friction estimate">
      <Real min="-1000000000.0" max="1000000000.0" unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="friction_estimation" valueReference="7" causality="parameter" variability="fixed" description="Online friction estimate for the feedforward: 1 (default) recursive least squares of (leg_force_applied - leg_force_total) on leg_rate over the legs off their end stops, forgetting with memory friction_memory, started at feedforward_friction and kept in [0, friction_estimate_limit x feedforward_friction]; the feedforward cancels the estimate. 0: the feedforward cancels feedforward_friction as given">
      <Integer start="1" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="friction_memory" valueReference="120" causality="parameter" variability="fixed" description="Memory of the friction estimate's forgetting: data this old weighs 1/e; a changed friction is tracked to 5 % within 4 memories while the legs move">
      <Real unit="s" start="1.0" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="friction_estimate_limit" valueReference="121" causality="parameter" variability="fixed" description="Upper bound of the friction estimate as a share of its prior (feedforward_friction, or design_friction with the feedforward off); the lower bound is 0">
      <Real unit="1" start="10.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="friction_estimate" valueReference="122" causality="output" variability="continuous" description="The leg friction the feedforward cancels: the online estimate (friction_estimation = 1) or feedforward_friction">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="mru_noise_v" valueReference="123" causality="parameter" variability="fixed" description="Motion reference unit at the deck inputs: RMS of the white noise on each axis of base_v, drawn once per communication step (0, the default: no noise)">
      <Real unit="m/s" displayUnit="mm/s" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="mru_noise_w" valueReference="124" causality="parameter" variability="fixed" description="Motion reference unit: RMS of the white noise on each axis of base_w">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="mru_bias_v[1]" valueReference="125" causality="parameter" variability="fixed" description="Motion reference unit: constant offset of base_v, world x">
      <Real unit="m/s" displayUnit="mm/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="mru_bias_v[2]" valueReference="126" causality="parameter" variability="fixed" description="Motion reference unit: constant offset of base_v, world y">
      <Real unit="m/s" displayUnit="mm/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="mru_bias_v[3]" valueReference="127" causality="parameter" variability="fixed" description="Motion reference unit: constant offset of base_v, world z">
      <Real unit="m/s" displayUnit="mm/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="mru_bias_w[1]" valueReference="128" causality="parameter" variability="fixed" description="Motion reference unit: constant offset of base_w, world x">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="mru_bias_w[2]" valueReference="129" causality="parameter" variability="fixed" description="Motion reference unit: constant offset of base_w, world y">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="mru_bias_w[3]" valueReference="130" causality="parameter" variability="fixed" description="Motion reference unit: constant offset of base_w, world z">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="mru_latency" valueReference="131" causality="parameter" variability="fixed" description="Motion reference unit: latency of its base_v and base_w, rounded to whole communication steps (communication_step)">
      <Real unit="s" displayUnit="ms" start="0.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="mru_seed" valueReference="8" causality="parameter" variability="fixed" description="Motion reference unit: seed of its noise (reproducible)">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="feedforward_lead" valueReference="132" causality="parameter" variability="fixed" description="How far ahead the feedforward extrapolates the deck twist it reads, linearly from its last two readings: mru_latency takes back the unit's latency; 0 (default) none. A Jacobi master's exchange needs none: the controller extrapolates over the measurement's age (the time since the master last set p, v, q or w) by itself. It differentiates the unit's noise too">
      <Real unit="s" displayUnit="ms" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="observer_bandwidth" valueReference="133" causality="parameter" variability="fixed" description="Disturbance observer (mode 0): bandwidth of the estimate of the wrench on the platform that the design model (nominal mass, inertia, passive damping at design_friction) does not explain, subtracted from the command; 0 (default) off. It is part of the loop the communication step is certified for: a bandwidth not stable at every corner of the envelope is refused at initialization, and so is one that closes less than 1e-6 of its gap per step (below 1e-6 / communication_step rad/s: its pole cannot be told from the unit circle)">
      <Real unit="rad/s" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="disturbance_force[1]" valueReference="134" causality="output" variability="continuous" description="Disturbance observer's estimate of the force on the platform the design model does not explain, world x (0 with observer_bandwidth = 0); the command subtracts it">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="disturbance_force[2]" valueReference="135" causality="output" variability="continuous" description="Disturbance observer's estimate of the force on the platform the design model does not explain, world y (0 with observer_bandwidth = 0); the command subtracts it">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="disturbance_force[3]" valueReference="136" causality="output" variability="continuous" description="Disturbance observer's estimate of the force on the platform the design model does not explain, world z (0 with observer_bandwidth = 0); the command subtracts it">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="disturbance_torque[1]" valueReference="137" causality="output" variability="continuous" description="Disturbance observer's estimate of the torque on the platform the design model does not explain, body x (0 with observer_bandwidth = 0); the command subtracts it">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="disturbance_torque[2]" valueReference="138" causality="output" variability="continuous" description="Disturbance observer's estimate of the torque on the platform the design model does not explain, body y (0 with observer_bandwidth = 0); the command subtracts it">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="disturbance_torque[3]" valueReference="139" causality="output" variability="continuous" description="Disturbance observer's estimate of the torque on the platform the design model does not explain, body z (0 with observer_bandwidth = 0); the command subtracts it">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="frequency_memory" valueReference="140" causality="parameter" variability="fixed" description="Time constant of the averages of the deck frequency estimate (deck_frequency)">
      <Real unit="s" start="60.0" min="0.001" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="deck_frequency" valueReference="141" causality="output" variability="continuous" description="The deck motion's dominant frequency, estimated online: sqrt(m2 / m0) of the legs' motion the deck alone gives them (platform held at its reference; lengths from base_p and base_rpy, rates from base_v and base_w), averaged over frequency_memory; 0 before the deck moved. With resonator_range above 1 the resonators follow it (resonator_frequency); otherwise they stay at sigma_r">
      <Real unit="rad/s" displayUnit="Hz"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="resonator_range" valueReference="142" causality="parameter" variability="fixed" description="Scheduled resonators (mode 0, design 0): above 1 the resonators follow deck_frequency within sigma_r / resonator_range to sigma_r * resonator_range (the harmonics in proportion), with gains scheduled on the square of that share from one LMI design certified over the whole range, moving frequencies included, and a sampled certificate at 7 frozen shares of it at every corner of the envelope; 1 (default): fixed at sigma_r">
      <Real unit="1" start="1.0" min="1.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="resonator_frequency" valueReference="143" causality="output" variability="continuous" description="The first resonant frequency in use: sigma_r, or with resonator_range above 1 deck_frequency limited to sigma_r / resonator_range .. sigma_r * resonator_range (sigma_r before the deck moved); the k-th resonator is at k times it">
      <Real unit="rad/s" displayUnit="Hz"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="measurement" valueReference="9" causality="parameter" variability="fixed" description="What the controller measures the top platform by: 0 (default) its world pose and twist from the inputs p, q, v and w (full-state measurement, as the dissertation's laboratory); 1 the legs' encoders, as a platform at sea: the inputs leg_length and leg_rate read by encoders (encoder_resolution, encoder_noise, encoder_rate_noise), the pose by forward kinematics on the deck's pose base_p, base_rpy and the twist from the rates on the deck's twist base_v, base_w; p, q, v and w are then not read">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="encoder_resolution" valueReference="144" causality="parameter" variability="fixed" description="Leg encoders (measurement = 1): one count of the length reading; each reading is rounded to whole counts (0: continuous)">
      <Real unit="m" displayUnit="mm" start="1e-06" min="0.0" max="0.01"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="encoder_noise" valueReference="145" causality="parameter" variability="fixed" description="Leg encoders (measurement = 1): RMS of the white noise on each length reading, drawn once per communication step">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="encoder_rate_noise" valueReference="146" causality="parameter" variability="fixed" description="Leg encoders (measurement = 1): RMS of the white noise on each extension-rate reading (the actuator's motor encoder), drawn once per communication step">
      <Real unit="m/s" displayUnit="mm/s" start="0.0001" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="encoder_seed" valueReference="10" causality="parameter" variability="fixed" description="Leg encoders: seed of their noise (reproducible)">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="p_est[1]" valueReference="147" causality="output" variability="continuous" description="The top platform's position the controller acts on, world x: the input p, or with measurement = 1 its estimate from the leg encoders and the deck (the reference stance before a measurement)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="p_est[2]" valueReference="148" causality="output" variability="continuous" description="The top platform's position the controller acts on, world y: the input p, or with measurement = 1 its estimate from the leg encoders and the deck (the reference stance before a measurement)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="p_est[3]" valueReference="149" causality="output" variability="continuous" description="The top platform's position the controller acts on, world z: the input p, or with measurement = 1 its estimate from the leg encoders and the deck (the reference stance before a measurement)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="rpy_est[1]" valueReference="150" causality="output" variability="continuous" description="The top platform's attitude the controller acts on, roll (Z-Y-X): from the input q, or with measurement = 1 estimated from the leg encoders and the deck">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="rpy_est[2]" valueReference="151" causality="output" variability="continuous" description="The top platform's attitude the controller acts on, pitch (Z-Y-X): from the input q, or with measurement = 1 estimated from the leg encoders and the deck">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="rpy_est[3]" valueReference="152" causality="output" variability="continuous" description="The top platform's attitude the controller acts on, yaw (Z-Y-X): from the input q, or with measurement = 1 estimated from the leg encoders and the deck">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="mru_position_noise[1]" valueReference="153" causality="parameter" variability="fixed" description="Motion reference unit: RMS of the smooth coloured (second-order Gauss-Markov, correlation time mru_error_time, rate RMS this over mru_error_time) error on the deck position it reports, world x (0, the default: none)">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="mru_position_noise[2]" valueReference="154" causality="parameter" variability="fixed" description="Motion reference unit: RMS of the smooth coloured (second-order Gauss-Markov, correlation time mru_error_time, rate RMS this over mru_error_time) error on the deck position it reports, world y (0, the default: none)">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="mru_position_noise[3]" valueReference="155" causality="parameter" variability="fixed" description="Motion reference unit: RMS of the smooth coloured (second-order Gauss-Markov, correlation time mru_error_time, rate RMS this over mru_error_time) error on the deck position it reports, world z (0, the default: none)">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="mru_position_gain_error[1]" valueReference="156" causality="parameter" variability="fixed" description="Motion reference unit: gain error of the deck position it reports, world x: it reads (1 + this) times the true value (0, the default: none)">
      <Real unit="1" start="0.0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="mru_position_gain_error[2]" valueReference="157" causality="parameter" variability="fixed" description="Motion reference unit: gain error of the deck position it reports, world y: it reads (1 + this) times the true value (0, the default: none)">
      <Real unit="1" start="0.0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="mru_position_gain_error[3]" valueReference="158" causality="parameter" variability="fixed" description="Motion reference unit: gain error of the deck position it reports, world z: it reads (1 + this) times the true value (0, the default: none)">
      <Real unit="1" start="0.0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="mru_attitude_noise[1]" valueReference="159" causality="parameter" variability="fixed" description="Motion reference unit: RMS of the smooth coloured (second-order Gauss-Markov, correlation time mru_error_time, rate RMS this over mru_error_time) error on the deck roll it reports (0, the default: none)">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0.0" max="0.1"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="mru_attitude_noise[2]" valueReference="160" causality="parameter" variability="fixed" description="Motion reference unit: RMS of the smooth coloured (second-order Gauss-Markov, correlation time mru_error_time, rate RMS this over mru_error_time) error on the deck pitch it reports (0, the default: none)">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0.0" max="0.1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="mru_attitude_noise[3]" valueReference="161" causality="parameter" variability="fixed" description="Motion reference unit: RMS of the smooth coloured (second-order Gauss-Markov, correlation time mru_error_time, rate RMS this over mru_error_time) error on the deck yaw it reports (0, the default: none)">
      <Real unit="rad" displayUnit="deg" start="0.0" min="0.0" max="0.1"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="mru_error_time" valueReference="162" causality="parameter" variability="fixed" description="Motion reference unit: correlation time of its coloured pose errors (mru_position_noise, mru_attitude_noise)">
      <Real unit="s" start="10.0" min="0.001" max="100000.0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="stroke_lookahead" valueReference="163" causality="parameter" variability="fixed" description="How far ahead the reference governor looks: a stance is kept only if every leg stays within stroke_margin of its stops on the measured deck and on the deck carried on by its measured twist over this time, so a leg closing on a stop at speed is met before it arrives (0: the deck as measured only)">
      <Real unit="s" displayUnit="ms" start="0.15" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="give_way_surge" valueReference="11" causality="parameter" variability="fixed" description="The reference governor's rank for surge (world x): when the deck moves beyond what the stroke compensates, lower ranks give way first, each as far as riding with the deck before the next gives any, and equal ranks together (default: yaw 1, surge and sway 2, heave, roll and pitch 3; all equal: the whole reference by one share)">
      <Integer start="2" min="1" max="6"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="give_way_sway" valueReference="12" causality="parameter" variability="fixed" description="The reference governor's rank for sway (world y): when the deck moves beyond what the stroke compensates, lower ranks give way first, each as far as riding with the deck before the next gives any, and equal ranks together (default: yaw 1, surge and sway 2, heave, roll and pitch 3; all equal: the whole reference by one share)">
      <Integer start="2" min="1" max="6"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="give_way_heave" valueReference="13" causality="parameter" variability="fixed" description="The reference governor's rank for heave (world z): when the deck moves beyond what the stroke compensates, lower ranks give way first, each as far as riding with the deck before the next gives any, and equal ranks together (default: yaw 1, surge and sway 2, heave, roll and pitch 3; all equal: the whole reference by one share)">
      <Integer start="3" min="1" max="6"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="give_way_roll" valueReference="14" causality="parameter" variability="fixed" description="The reference governor's rank for roll (about the deck x axis): when the deck moves beyond what the stroke compensates, lower ranks give way first, each as far as riding with the deck before the next gives any, and equal ranks together (default: yaw 1, surge and sway 2, heave, roll and pitch 3; all equal: the whole reference by one share)">
      <Integer start="3" min="1" max="6"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="give_way_pitch" valueReference="15" causality="parameter" variability="fixed" description="The reference governor's rank for pitch (about the deck y axis): when the deck moves beyond what the stroke compensates, lower ranks give way first, each as far as riding with the deck before the next gives any, and equal ranks together (default: yaw 1, surge and sway 2, heave, roll and pitch 3; all equal: the whole reference by one share)">
      <Integer start="3" min="1" max="6"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="give_way_yaw" valueReference="16" causality="parameter" variability="fixed" description="The reference governor's rank for yaw (about the deck z axis): when the deck moves beyond what the stroke compensates, lower ranks give way first, each as far as riding with the deck before the next gives any, and equal ranks together (default: yaw 1, surge and sway 2, heave, roll and pitch 3; all equal: the whole reference by one share)">
      <Integer start="1" min="1" max="6"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="dof_share[1]" valueReference="164" causality="output" variability="continuous" description="The share of the surge (world x) compensation the reference governor keeps: 1 = held at the user's reference, 0 = riding with the deck (reference_share is the smallest of the six)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="dof_share[2]" valueReference="165" causality="output" variability="continuous" description="The share of the sway (world y) compensation the reference governor keeps: 1 = held at the user's reference, 0 = riding with the deck (reference_share is the smallest of the six)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="dof_share[3]" valueReference="166" causality="output" variability="continuous" description="The share of the heave (world z) compensation the reference governor keeps: 1 = held at the user's reference, 0 = riding with the deck (reference_share is the smallest of the six)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="dof_share[4]" valueReference="167" causality="output" variability="continuous" description="The share of the roll (about the deck x axis) compensation the reference governor keeps: 1 = held at the user's reference, 0 = riding with the deck (reference_share is the smallest of the six)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="dof_share[5]" valueReference="168" causality="output" variability="continuous" description="The share of the pitch (about the deck y axis) compensation the reference governor keeps: 1 = held at the user's reference, 0 = riding with the deck (reference_share is the smallest of the six)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="dof_share[6]" valueReference="169" causality="output" variability="continuous" description="The share of the yaw (about the deck z axis) compensation the reference governor keeps: 1 = held at the user's reference, 0 = riding with the deck (reference_share is the smallest of the six)">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 78 79 80 81 82 83 103 104 105 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="2" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 78 79 80 81 82 83 103 104 105 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="3" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 78 79 80 81 82 83 103 104 105 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="4" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 78 79 80 81 82 83 103 104 105 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="5" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 78 79 80 81 82 83 103 104 105 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="6" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 78 79 80 81 82 83 103 104 105 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="7" dependencies="19 22 23 24 25 26 32 35 36 37 38 39 40 78 79 80 81 82 83 103 107 108 111 112 113 114 115 116"/>
      <Unknown index="8" dependencies="20 22 23 24 25 27 33 35 36 37 38 39 40 78 79 80 81 82 83 104 106 108 111 112 113 114 115 116"/>
      <Unknown index="9" dependencies="21 22 23 24 25 28 34 35 36 38 39 40 78 79 80 81 82 83 105 106 107 111 112 113 114 115 116"/>
      <Unknown index="10" dependencies="22 23 24 25 29 30 31 35 36 37 41 42 43 78 79 80 81 82 83 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="11" dependencies="22 23 24 25 29 30 31 35 36 37 41 42 43 78 79 80 81 82 83 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="12" dependencies="22 23 24 25 29 30 31 35 36 37 41 42 43 78 79 80 81 82 83 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="13" dependencies="19 22 23 24 25 32 35 36 37 38 78 79 80 81 82 83"/>
      <Unknown index="14" dependencies="20 22 23 24 25 33 35 36 37 39 78 79 80 81 82 83"/>
      <Unknown index="15" dependencies="21 22 23 24 25 34 35 36 40 78 79 80 81 82 83"/>
      <Unknown index="16" dependencies="22 23 24 25 35 36 37 41 42 43 78 79 80 81 82 83"/>
      <Unknown index="17" dependencies="22 23 24 25 35 36 37 41 42 43 78 79 80 81 82 83"/>
      <Unknown index="18" dependencies="22 23 24 25 35 36 37 41 42 43 78 79 80 81 82 83"/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="145" dependencies="22 23 24 25 26 35 36 37 78 79 80 81 82 83 103 107 108 111 112 113 114 115 116"/>
      <Unknown index="146" dependencies="22 23 24 25 27 35 36 37 78 79 80 81 82 83 104 106 108 111 112 113 114 115 116"/>
      <Unknown index="147" dependencies="22 23 24 25 28 35 36 78 79 80 81 82 83 105 106 107 111 112 113 114 115 116"/>
      <Unknown index="148" dependencies="22 23 24 25 29 78 79 80 81 82 83 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="149" dependencies="22 23 24 25 30 78 79 80 81 82 83 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="150" dependencies="22 23 24 25 31 78 79 80 81 82 83 106 107 108 111 112 113 114 115 116"/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="160" dependencies="19 22 23 24 25 32 35 36 37 78 79 80 81 82 83"/>
      <Unknown index="161" dependencies="20 22 23 24 25 33 35 36 37 78 79 80 81 82 83"/>
      <Unknown index="162" dependencies="21 22 23 24 25 34 35 36 78 79 80 81 82 83"/>
      <Unknown index="163" dependencies="22 23 24 25 35 36 78 79 80 81 82 83"/>
      <Unknown index="164" dependencies="22 23 24 25 35 36 78 79 80 81 82 83"/>
      <Unknown index="165" dependencies="22 23 24 25 35 36 37 78 79 80 81 82 83"/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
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
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="85"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="94"/>
      <Unknown index="132"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="152"/>
      <Unknown index="154"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
