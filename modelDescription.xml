<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RunwayFriction" guid="{d604a6af-3e91-925f-aadc-d2de26144618}" description="Tyre-runway friction coefficient of a landing aircraft from flight-data-recorder parameters (force and moment equilibrium of the ground roll). The FMU keeps its own FDR frame clock (fdr_interval); communication steps may have any size up to one frame." generationTool="runway-friction-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RunwayFriction" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="ft" factor="3.280839895013123"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kt" factor="1.9438444924406046"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1.0" offset="-273.15"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="psi" factor="0.00014503773773020924"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad parameters, step-size violations"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Internal failures; the instance is unusable"/>
    <Category name="logAll" description="Debug messages (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.125"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="aircraft_file" valueReference="1" description="Aircraft file (TOML); a relative path is resolved against the FMU&apos;s resources folder, an absolute path is used as is, empty selects the built-in default aircraft" causality="parameter" variability="fixed" initial="exact">
      <String start="bizjet.toml"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="fdr_interval" valueReference="2" description="FDR frame interval: the FMU&apos;s own frame clock takes one frame of the inputs at each instant start time + k fdr_interval; communication steps may have any size up to fdr_interval" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.125" unit="s" min="0.001" max="2.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="filter_window" valueReference="3" description="Filter window length in FDR frames (odd, 3 to 129); 0 derives it from filter_window_duration. Estimates lag the input by (frames - 1)/2 frames" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="129"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="smooth_measurements" valueReference="4" description="Smooth every measured signal over the filter window (true) or only delay it (false)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="runway_heading" valueReference="5" description="True heading of the runway centre line in the landing direction" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="runway_gradient" valueReference="6" description="Runway gradient along the landing direction, positive uphill (below 0.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="rad" displayUnit="deg" min="-0.19" max="0.19"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="use_external_aero" valueReference="7" description="Use the ext_aero_* inputs instead of the built-in aerodynamic model" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="min_total_load_fraction" valueReference="8" description="Minimum total normal load, as a fraction of the weight, for a valid estimate" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="min_gear_load_fraction" valueReference="9" description="Minimum quasi-static normal load on each gear, as a fraction of the weight, for a valid estimate (a floor beside min_gear_static_fraction)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="min_ground_speed" valueReference="10" description="Minimum ground speed for a valid estimate" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" unit="m/s" displayUnit="kt" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="aircraft_mass" valueReference="11" description="Default mass (replaces mass.mass_kg of the aircraft file with override_mass); used when the mass input is 0" causality="parameter" variability="fixed" initial="exact">
      <Real start="6400.0" unit="kg" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="aircraft_cg_x" valueReference="12" description="CG x from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[0])" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="aircraft_cg_y" valueReference="13" description="CG y from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[1])" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="aircraft_cg_z" valueReference="14" description="CG z from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[2])" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="aircraft_ixx" valueReference="15" description="Roll inertia about the CG (with override_inertia: replaces mass.ixx_kg_m2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="32300.0" unit="kg.m2" min="0.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="aircraft_iyy" valueReference="16" description="Pitch inertia about the CG (with override_inertia: replaces mass.iyy_kg_m2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="43500.0" unit="kg.m2" min="0.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="aircraft_izz" valueReference="17" description="Yaw inertia about the CG (with override_inertia: replaces mass.izz_kg_m2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="71400.0" unit="kg.m2" min="0.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="aircraft_ixz" valueReference="18" description="Product of inertia Ixz (with override_inertia: replaces mass.ixz_kg_m2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1500.0" unit="kg.m2" min="-10000000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="nose_gear_x" valueReference="19" description="Nose tyre contact point x, body axes from the reference point (with override_nose_gear: replaces gear.nose.contact_m[0])" causality="parameter" variability="fixed" initial="exact">
      <Real start="5.95" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="nose_gear_y" valueReference="20" description="Nose tyre contact point y (with override_nose_gear: replaces gear.nose.contact_m[1])" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="nose_gear_z" valueReference="21" description="Nose tyre contact point z (with override_nose_gear: replaces gear.nose.contact_m[2])" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="left_gear_x" valueReference="22" description="Left main tyre contact point x (with override_left_gear: replaces gear.left.contact_m[0])" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.55" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="left_gear_y" valueReference="23" description="Left main tyre contact point y (with override_left_gear: replaces gear.left.contact_m[1])" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.65" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="left_gear_z" valueReference="24" description="Left main tyre contact point z (with override_left_gear: replaces gear.left.contact_m[2])" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="right_gear_x" valueReference="25" description="Right main tyre contact point x (with override_right_gear: replaces gear.right.contact_m[0])" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.55" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="right_gear_y" valueReference="26" description="Right main tyre contact point y (with override_right_gear: replaces gear.right.contact_m[1])" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.65" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="right_gear_z" valueReference="27" description="Right main tyre contact point z (with override_right_gear: replaces gear.right.contact_m[2])" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" unit="m" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="specific_force_x" valueReference="28" description="Accelerometer specific force along body x (longitudinal acceleration; 0 at rest). Plausible range -19.6133 to 19.6133 m/s2; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="specific_force_y" valueReference="29" description="Accelerometer specific force along body y (lateral acceleration). Plausible range -19.6133 to 19.6133 m/s2; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="specific_force_z" valueReference="30" description="Accelerometer specific force along body z (body z is down: -1 g at rest on level ground). Plausible range -39.2266 to 9.80665 m/s2; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="-9.80665" unit="m/s2" displayUnit="g"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="roll" valueReference="31" description="Roll angle. Plausible range -3.141592653589793 to 3.141592653589793 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="pitch" valueReference="32" description="Pitch angle. Plausible range -1.5707963267948966 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="heading" valueReference="33" description="True heading (yaw angle). Plausible range -6.283185307179586 to 6.283185307179586 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="body_rate_p" valueReference="34" description="Body roll rate (used when body_rates_available). Plausible range -3.141592653589793 to 3.141592653589793 rad/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="body_rate_q" valueReference="35" description="Body pitch rate (used when body_rates_available). Plausible range -3.141592653589793 to 3.141592653589793 rad/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="body_rate_r" valueReference="36" description="Body yaw rate (used when body_rates_available). Plausible range -3.141592653589793 to 3.141592653589793 rad/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="body_rates_available" valueReference="37" description="True when the recorder supplies body rates; otherwise they are derived from the Euler angles" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="alpha" valueReference="38" description="Angle of attack. Plausible range -1.5707963267948966 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="beta" valueReference="39" description="Angle of sideslip. Plausible range -1.5707963267948966 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="true_airspeed" valueReference="40" description="True airspeed. Plausible range 0.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m/s" displayUnit="kt"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ground_speed" valueReference="41" description="Ground speed. Plausible range 0.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m/s" displayUnit="kt"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="pressure_altitude" valueReference="42" description="Pressure altitude. Plausible range -1000.0 to 11000.0 m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="outside_air_temperature" valueReference="43" description="Outside (static) air temperature. Plausible range 150.0 to 350.0 K; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="288.15" unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="thrust_1" valueReference="44" description="Net thrust of engine 1 along its thrust line, negative in reverse. Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="thrust_2" valueReference="45" description="Net thrust of engine 2 along its thrust line, negative in reverse. Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="thrust_3" valueReference="46" description="Net thrust of engine 3 (ignored when the aircraft has fewer engines). Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="thrust_4" valueReference="47" description="Net thrust of engine 4 (ignored when the aircraft has fewer engines). Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="mass" valueReference="48" description="Gross mass from the FDR; 0 means not recorded and selects aircraft_mass. Plausible range 0.0 to 1000000.0 kg; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="kg"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="flap" valueReference="49" description="Flap deflection. Plausible range -0.1 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="spoiler" valueReference="50" description="Spoiler deployment, 0 stowed to 1 fully deployed. Plausible range 0.0 to 1.0; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="brake_pressure_left" valueReference="51" description="Left brake pressure (reported only; used when brake_pressure_available). Plausible range -1000000.0 to 50000000.0 Pa; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="Pa" displayUnit="psi"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="brake_pressure_right" valueReference="52" description="Right brake pressure (reported only; used when brake_pressure_available). Plausible range -1000000.0 to 50000000.0 Pa; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="Pa" displayUnit="psi"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="brake_pressure_available" valueReference="53" description="True when the recorder supplies brake pressures" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="on_ground" valueReference="54" description="Air/ground discrete: true on ground (used when on_ground_known)" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="on_ground_known" valueReference="55" description="True when the air/ground discrete is recorded" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="height_above_runway" valueReference="56" description="Height of the aerodynamic reference above the runway for ground effect (used when height_above_runway_available). Plausible range -1.0 to 10000.0 m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m" displayUnit="ft"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="height_above_runway_available" valueReference="57" description="True when height_above_runway is measured; otherwise the aircraft file&apos;s on-ground value is used (on airborne frames with runway_pressure_altitude_available, that value plus the pressure altitude above the runway&apos;s)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="ext_aero_force_x" valueReference="58" description="External aerodynamic force about the CG, body x (used with use_external_aero). Plausible range -10000000.0 to 10000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="ext_aero_force_y" valueReference="59" description="External aerodynamic force, body y (used with use_external_aero). Plausible range -10000000.0 to 10000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="ext_aero_force_z" valueReference="60" description="External aerodynamic force, body z (used with use_external_aero). Plausible range -10000000.0 to 10000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="ext_aero_moment_x" valueReference="61" description="External aerodynamic moment about the CG, body x (used with use_external_aero). Plausible range -1000000000.0 to 1000000000.0 N.m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="ext_aero_moment_y" valueReference="62" description="External aerodynamic moment about the CG, body y (used with use_external_aero). Plausible range -1000000000.0 to 1000000000.0 N.m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="ext_aero_moment_z" valueReference="63" description="External aerodynamic moment about the CG, body z (used with use_external_aero). Plausible range -1000000000.0 to 1000000000.0 N.m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="ext_aero_available" valueReference="64" description="True when the ext_aero_* inputs hold a value this frame (with use_external_aero)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="nose_normal_load" valueReference="65" description="Nose gear normal load (runway normal)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="nose_longitudinal_friction" valueReference="66" description="Nose gear longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="nose_lateral_friction" valueReference="67" description="Nose gear lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="left_normal_load" valueReference="68" description="Left main gear normal load" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="left_longitudinal_friction" valueReference="69" description="Left main gear longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="left_lateral_friction" valueReference="70" description="Left main gear lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="right_normal_load" valueReference="71" description="Right main gear normal load" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="right_longitudinal_friction" valueReference="72" description="Right main gear longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="right_lateral_friction" valueReference="73" description="Right main gear lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="total_normal_load" valueReference="74" description="Total normal load on all gears" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="longitudinal_friction" valueReference="75" description="Total longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="lateral_friction" valueReference="76" description="Total lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="mu_longitudinal" valueReference="77" description="Longitudinal friction over total normal load (0 when not valid)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="mu_lateral" valueReference="78" description="Lateral friction over total normal load (0 when not valid)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="mu_braking" valueReference="79" description="Main-gear braking coefficient: longitudinal friction less nose rolling resistance over main-gear load (0 when not valid)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="mu_sigma" valueReference="80" description="One-sigma uncertainty of mu_longitudinal: accelerometer noise and bias, attitude, differentiated-attitude angular accelerations, mass, lift, drag and thrust factors from the aircraft file&apos;s uncertainty table (0 when not valid)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="valid" valueReference="81" description="True when the estimate is valid (status = 0)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="status" valueReference="82" description="Reasons the estimate is not valid, as bits: 1 warming up, 2 input invalid, 4 airborne, 8 low total load, 16 gear unloaded, 32 low speed, 64 no external aero, 128 a replaced frame in the filter window, 256 frame spacing broke (window restarted)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="estimate_time" valueReference="83" description="Time of the FDR frame the outputs describe: the newest input&apos;s communication point less the filter delay" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="override_mass" valueReference="84" description="True: aircraft_mass (if set) replaces mass.mass_kg of the aircraft file; false: the file&apos;s value is used" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="override_cg" valueReference="85" description="True: the aircraft_cg_* parameters that were set replace mass.cg_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="override_inertia" valueReference="86" description="True: the aircraft_ixx/iyy/izz/ixz parameters that were set replace the aircraft file&apos;s; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="override_nose_gear" valueReference="87" description="True: the nose_gear_* parameters that were set replace gear.nose.contact_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="override_left_gear" valueReference="88" description="True: the left_gear_* parameters that were set replace gear.left.contact_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="override_right_gear" valueReference="89" description="True: the right_gear_* parameters that were set replace gear.right.contact_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="filter_window_duration" valueReference="90" description="Filter window span from oldest to newest frame; frames = duration / fdr_interval + 1, rounded, then up to odd, at least 5 (used when filter_window = 0). 1 s keeps the nose-load noise of twice-differentiated pitch below 0.25 % of the weight from 8 Hz up" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0" unit="s" min="0.01" max="10.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="min_gear_static_fraction" valueReference="91" description="Minimum quasi-static normal load on each gear, as a fraction of that gear&apos;s static load at the current mass, for a valid estimate" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="elevator" valueReference="92" description="Elevator deflection, positive trailing edge down; enters lift and pitching moment through aero.cl_elevator_per_rad and aero.cm_elevator_per_rad (0 when not recorded). Plausible range -0.7853981633974483 to 0.7853981633974483 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="stabiliser" valueReference="93" description="Horizontal stabiliser incidence, positive leading edge up; enters lift and pitching moment through aero.cl_stabiliser_per_rad and aero.cm_stabiliser_per_rad (0 when not recorded). Plausible range -0.7853981633974483 to 0.7853981633974483 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="mu_braking_sigma" valueReference="94" description="One-sigma uncertainty of mu_braking from the same sources as mu_sigma (0 when not valid)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="max_brake_pressure" valueReference="95" description="Maximum brake pressure of the brake system, for the friction-limited decision from recorded brake pressure (default a 3000 psi system)" causality="parameter" variability="fixed" initial="exact">
      <Real start="20684000.0" unit="Pa" displayUnit="psi" min="100000.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="antiskid_active" valueReference="96" description="Antiskid active (releasing) discrete (used when antiskid_active_known)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="antiskid_active_known" valueReference="97" description="True when the recorder supplies the antiskid-active discrete" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="wheel_speed_left" valueReference="98" description="Left main-wheel peripheral speed (used when wheel_speeds_available). Plausible range -1.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m/s" displayUnit="kt"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="wheel_speed_right" valueReference="99" description="Right main-wheel peripheral speed (used when wheel_speeds_available). Plausible range -1.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete">
      <Real start="0.0" unit="m/s" displayUnit="kt"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="wheel_speeds_available" valueReference="100" description="True when the recorder supplies main-wheel speeds" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="friction_limited" valueReference="101" description="True when the braking of the described frame was limited by the runway&apos;s friction (antiskid cycling, wheel slip at its limit, or brake pressure near maximum while the deceleration does not follow): mu_braking then measures the runway; false: mu_braking is the friction used, a lower bound" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="friction_limited_evidence" valueReference="102" description="What decided friction_limited: 0 nothing recorded that could tell (not limited), 1 antiskid discrete, 2 wheel slip, 3 brake pressure" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="online_calibration" valueReference="103" description="Calibrate the aircraft model on this flight in real time: fit on the approach and the free roll, freeze at brake application, apply the ground-roll factors to the braking estimate (docs/fmu.md, Real-time calibration). Off by default: the outputs are then the uncalibrated estimate and calibration_state is 0" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="calibration_state" valueReference="104" description="Real-time calibration: 0 off (online_calibration false), 1 collecting the approach, 2 collecting the free roll, 3 frozen (brakes applied: the ground-roll factors are applied to the outputs); in estimate time (the frame estimate_time describes)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="mu_longitudinal_uncalibrated" valueReference="105" description="mu_longitudinal with the aircraft file as it is (equal to mu_longitudinal unless calibration_state = 3)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="mu_braking_uncalibrated" valueReference="106" description="mu_braking with the aircraft file as it is (equal to mu_braking unless calibration_state = 3)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="approach_lift_scale" valueReference="107" description="Approach (airborne) configuration: lift scale (every CL term); the a priori value 1 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="approach_lift_scale_sigma" valueReference="108" description="One-sigma uncertainty of approach_lift_scale (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="approach_lift_scale_status" valueReference="109" description="approach_lift_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="approach_drag_scale" valueReference="110" description="Approach (airborne) configuration: drag scale (every CD term); the a priori value 1 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="approach_drag_scale_sigma" valueReference="111" description="One-sigma uncertainty of approach_drag_scale (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="approach_drag_scale_status" valueReference="112" description="approach_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="approach_thrust_scale" valueReference="113" description="Approach (airborne) configuration: forward thrust scale; the a priori value 1 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="approach_thrust_scale_sigma" valueReference="114" description="One-sigma uncertainty of approach_thrust_scale (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="approach_thrust_scale_status" valueReference="115" description="approach_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="approach_pitch_trim" valueReference="116" description="Approach (airborne) configuration: pitching-moment trim added to cm0; the a priori value 0 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="approach_pitch_trim_sigma" valueReference="117" description="One-sigma uncertainty of approach_pitch_trim (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="approach_pitch_trim_status" valueReference="118" description="approach_pitch_trim: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="approach_accel_bias_x" valueReference="119" description="Approach (airborne) configuration: x accelerometer bias, subtracted from specific_force_x; the a priori value 0 until identified; shared with the ground roll (ground_roll_accel_bias_x)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="approach_accel_bias_x_sigma" valueReference="120" description="One-sigma uncertainty of approach_accel_bias_x (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="approach_accel_bias_x_status" valueReference="121" description="approach_accel_bias_x: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="approach_accel_bias_z" valueReference="122" description="Approach (airborne) configuration: z accelerometer bias, subtracted from specific_force_z; the a priori value 0 until identified; shared with the ground roll (ground_roll_accel_bias_z)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="approach_accel_bias_z_sigma" valueReference="123" description="One-sigma uncertainty of approach_accel_bias_z (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="approach_accel_bias_z_status" valueReference="124" description="approach_accel_bias_z: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="ground_roll_drag_scale" valueReference="125" description="Ground roll: drag scale in the ground configuration (every CD term), fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="ground_roll_drag_scale_sigma" valueReference="126" description="One-sigma uncertainty of ground_roll_drag_scale" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="ground_roll_drag_scale_status" valueReference="127" description="ground_roll_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="ground_roll_spoiler_drag_scale" valueReference="128" description="Ground roll: spoiler drag increment&apos;s own scale, additive to the drag scale, fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="ground_roll_spoiler_drag_scale_sigma" valueReference="129" description="One-sigma uncertainty of ground_roll_spoiler_drag_scale" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="ground_roll_spoiler_drag_scale_status" valueReference="130" description="ground_roll_spoiler_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="ground_roll_thrust_scale" valueReference="131" description="Ground roll: forward (idle) thrust scale, fitted on the free roll (the approach&apos;s own is approach_thrust_scale), frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="ground_roll_thrust_scale_sigma" valueReference="132" description="One-sigma uncertainty of ground_roll_thrust_scale" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="ground_roll_thrust_scale_status" valueReference="133" description="ground_roll_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="ground_roll_reverse_thrust_scale" valueReference="134" description="Ground roll: reverse thrust scale, fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="ground_roll_reverse_thrust_scale_sigma" valueReference="135" description="One-sigma uncertainty of ground_roll_reverse_thrust_scale" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="ground_roll_reverse_thrust_scale_status" valueReference="136" description="ground_roll_reverse_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="ground_roll_accel_bias_x" valueReference="137" description="Ground roll: x accelerometer bias, shared by the configurations: fitted on the approach and the free roll together (equal to approach_accel_bias_x), frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="ground_roll_accel_bias_x_sigma" valueReference="138" description="One-sigma uncertainty of ground_roll_accel_bias_x" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="ground_roll_accel_bias_x_status" valueReference="139" description="ground_roll_accel_bias_x: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="ground_roll_accel_bias_z" valueReference="140" description="Ground roll: z accelerometer bias, shared by the configurations: fitted on the approach and the free roll together (equal to approach_accel_bias_z), frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="ground_roll_accel_bias_z_sigma" valueReference="141" description="One-sigma uncertainty of ground_roll_accel_bias_z" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="ground_roll_accel_bias_z_status" valueReference="142" description="ground_roll_accel_bias_z: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="ground_roll_correction" valueReference="143" description="The free roll&apos;s correction of drag less idle thrust (and x bias): the retarding force the ground-roll factors add at the free roll&apos;s mean frame, positive when the file&apos;s drag less thrust was too small; determined even when drag and thrust are not separated" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="ground_roll_correction_sigma" valueReference="144" description="One-sigma uncertainty of ground_roll_correction, from the factors&apos; full covariance" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="runway_pressure_altitude" valueReference="145" description="Pressure altitude of the runway&apos;s touchdown zone (used when runway_pressure_altitude_available): an airborne frame (on_ground_known and on_ground false) without height_above_runway_available then has the height above the runway of the aircraft file&apos;s on-ground value plus max(0, pressure_altitude - runway_pressure_altitude): the approach&apos;s ground effect, and rows for the real-time calibration&apos;s approach fit. From the airport elevation and the QNH, or the recorder&apos;s on-ground pressure altitude at the same airport (docs/fmu.md, Real-time calibration); -1000 m to 6000 m covers every runway at any QNH" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m" displayUnit="ft" min="-1000.0" max="6000.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="runway_pressure_altitude_available" valueReference="146" description="True when runway_pressure_altitude is given: the approach&apos;s airborne frames without a measured height get one from the pressure altitude; false: they keep the aircraft file&apos;s on-ground value (and the real-time calibration uses no approach rows without height_above_runway_available)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="ground_roll_lift_scale" valueReference="147" description="Ground roll: lift scale (every CL term) in the ground configuration; the free roll does not see it, the approach&apos;s approach_lift_scale reaches it through the configuration coupling (one sigma 5 % apart); frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="ground_roll_lift_scale_sigma" valueReference="148" description="One-sigma uncertainty of ground_roll_lift_scale" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="ground_roll_lift_scale_status" valueReference="149" description="ground_roll_lift_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="ground_roll_pitch_trim" valueReference="150" description="Ground roll: pitching-moment trim added to cm0 in the ground configuration; from the approach&apos;s approach_pitch_trim through the configuration coupling (one sigma 0.008 apart); frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="ground_roll_pitch_trim_sigma" valueReference="151" description="One-sigma uncertainty of ground_roll_pitch_trim" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="ground_roll_pitch_trim_status" valueReference="152" description="ground_roll_pitch_trim: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="95"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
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
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="95"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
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
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
