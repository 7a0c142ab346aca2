<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RunwayFriction" instantiationToken="{d604a6af-3e91-925f-aadc-d2de26144618}" description="Tyre-runway friction coefficient of a landing aircraft from flight-data-recorder parameters (force and moment equilibrium of the ground roll). The FMU keeps its own FDR frame clock (fdr_interval); communication steps may have any size up to one frame." generationTool="runway-friction-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="RunwayFriction" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <String name="aircraft_file" valueReference="1" description="Aircraft file (TOML); a relative path is resolved against the FMU&apos;s resources folder, an absolute path is used as is, empty selects the built-in default aircraft" causality="parameter" variability="fixed" initial="exact">
      <Start value="bizjet.toml"/>
    </String>
    <Float64 name="fdr_interval" valueReference="2" description="FDR frame interval: the FMU&apos;s own frame clock takes one frame of the inputs at each instant start time + k fdr_interval; communication steps may have any size up to fdr_interval" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.001" max="2.0" start="0.125"/>
    <Int32 name="filter_window" valueReference="3" description="Filter window length in FDR frames (odd, 3 to 129); 0 derives it from filter_window_duration. Estimates lag the input by (frames - 1)/2 frames" causality="parameter" variability="fixed" initial="exact" min="0" max="129" start="0"/>
    <Boolean name="smooth_measurements" valueReference="4" description="Smooth every measured signal over the filter window (true) or only delay it (false)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="runway_heading" valueReference="5" description="True heading of the runway centre line in the landing direction" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    <Float64 name="runway_gradient" valueReference="6" description="Runway gradient along the landing direction, positive uphill (below 0.2 rad)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-0.19" max="0.19" start="0.0"/>
    <Boolean name="use_external_aero" valueReference="7" description="Use the ext_aero_* inputs instead of the built-in aerodynamic model" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="min_total_load_fraction" valueReference="8" description="Minimum total normal load, as a fraction of the weight, for a valid estimate" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.3"/>
    <Float64 name="min_gear_load_fraction" valueReference="9" description="Minimum quasi-static normal load on each gear, as a fraction of the weight, for a valid estimate (a floor beside min_gear_static_fraction)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="min_ground_speed" valueReference="10" description="Minimum ground speed for a valid estimate" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="kt" min="0.0" max="100.0" start="1.0"/>
    <Float64 name="aircraft_mass" valueReference="11" description="Default mass (replaces mass.mass_kg of the aircraft file with override_mass); used when the mass input is 0" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1.0" max="1000000.0" start="6400.0"/>
    <Float64 name="aircraft_cg_x" valueReference="12" description="CG x from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[0])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="aircraft_cg_y" valueReference="13" description="CG y from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[1])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="aircraft_cg_z" valueReference="14" description="CG z from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[2])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="aircraft_ixx" valueReference="15" description="Roll inertia about the CG (with override_inertia: replaces mass.ixx_kg_m2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="10000000000.0" start="32300.0"/>
    <Float64 name="aircraft_iyy" valueReference="16" description="Pitch inertia about the CG (with override_inertia: replaces mass.iyy_kg_m2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="10000000000.0" start="43500.0"/>
    <Float64 name="aircraft_izz" valueReference="17" description="Yaw inertia about the CG (with override_inertia: replaces mass.izz_kg_m2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" max="10000000000.0" start="71400.0"/>
    <Float64 name="aircraft_ixz" valueReference="18" description="Product of inertia Ixz (with override_inertia: replaces mass.ixz_kg_m2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10000000000.0" max="10000000000.0" start="1500.0"/>
    <Float64 name="nose_gear_x" valueReference="19" description="Nose tyre contact point x, body axes from the reference point (with override_nose_gear: replaces gear.nose.contact_m[0])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="5.95"/>
    <Float64 name="nose_gear_y" valueReference="20" description="Nose tyre contact point y (with override_nose_gear: replaces gear.nose.contact_m[1])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="nose_gear_z" valueReference="21" description="Nose tyre contact point z (with override_nose_gear: replaces gear.nose.contact_m[2])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="1.5"/>
    <Float64 name="left_gear_x" valueReference="22" description="Left main tyre contact point x (with override_left_gear: replaces gear.left.contact_m[0])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="-0.55"/>
    <Float64 name="left_gear_y" valueReference="23" description="Left main tyre contact point y (with override_left_gear: replaces gear.left.contact_m[1])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="-1.65"/>
    <Float64 name="left_gear_z" valueReference="24" description="Left main tyre contact point z (with override_left_gear: replaces gear.left.contact_m[2])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="1.5"/>
    <Float64 name="right_gear_x" valueReference="25" description="Right main tyre contact point x (with override_right_gear: replaces gear.right.contact_m[0])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="-0.55"/>
    <Float64 name="right_gear_y" valueReference="26" description="Right main tyre contact point y (with override_right_gear: replaces gear.right.contact_m[1])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="1.65"/>
    <Float64 name="right_gear_z" valueReference="27" description="Right main tyre contact point z (with override_right_gear: replaces gear.right.contact_m[2])" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="1.5"/>
    <Float64 name="specific_force_x" valueReference="28" description="Accelerometer specific force along body x (longitudinal acceleration; 0 at rest). Plausible range -19.6133 to 19.6133 m/s2; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m/s2" displayUnit="g" start="0.0"/>
    <Float64 name="specific_force_y" valueReference="29" description="Accelerometer specific force along body y (lateral acceleration). Plausible range -19.6133 to 19.6133 m/s2; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m/s2" displayUnit="g" start="0.0"/>
    <Float64 name="specific_force_z" valueReference="30" description="Accelerometer specific force along body z (body z is down: -1 g at rest on level ground). Plausible range -39.2266 to 9.80665 m/s2; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m/s2" displayUnit="g" start="-9.80665"/>
    <Float64 name="roll" valueReference="31" description="Roll angle. Plausible range -3.141592653589793 to 3.141592653589793 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="pitch" valueReference="32" description="Pitch angle. Plausible range -1.5707963267948966 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="heading" valueReference="33" description="True heading (yaw angle). Plausible range -6.283185307179586 to 6.283185307179586 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="body_rate_p" valueReference="34" description="Body roll rate (used when body_rates_available). Plausible range -3.141592653589793 to 3.141592653589793 rad/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="body_rate_q" valueReference="35" description="Body pitch rate (used when body_rates_available). Plausible range -3.141592653589793 to 3.141592653589793 rad/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="body_rate_r" valueReference="36" description="Body yaw rate (used when body_rates_available). Plausible range -3.141592653589793 to 3.141592653589793 rad/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Boolean name="body_rates_available" valueReference="37" description="True when the recorder supplies body rates; otherwise they are derived from the Euler angles" causality="input" variability="discrete" start="false"/>
    <Float64 name="alpha" valueReference="38" description="Angle of attack. Plausible range -1.5707963267948966 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="beta" valueReference="39" description="Angle of sideslip. Plausible range -1.5707963267948966 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="true_airspeed" valueReference="40" description="True airspeed. Plausible range 0.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m/s" displayUnit="kt" start="0.0"/>
    <Float64 name="ground_speed" valueReference="41" description="Ground speed. Plausible range 0.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m/s" displayUnit="kt" start="0.0"/>
    <Float64 name="pressure_altitude" valueReference="42" description="Pressure altitude. Plausible range -1000.0 to 11000.0 m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m" displayUnit="ft" start="0.0"/>
    <Float64 name="outside_air_temperature" valueReference="43" description="Outside (static) air temperature. Plausible range 150.0 to 350.0 K; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="K" displayUnit="degC" start="288.15"/>
    <Float64 name="thrust_1" valueReference="44" description="Net thrust of engine 1 along its thrust line, negative in reverse. Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N" displayUnit="kN" start="0.0"/>
    <Float64 name="thrust_2" valueReference="45" description="Net thrust of engine 2 along its thrust line, negative in reverse. Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N" displayUnit="kN" start="0.0"/>
    <Float64 name="thrust_3" valueReference="46" description="Net thrust of engine 3 (ignored when the aircraft has fewer engines). Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N" displayUnit="kN" start="0.0"/>
    <Float64 name="thrust_4" valueReference="47" description="Net thrust of engine 4 (ignored when the aircraft has fewer engines). Plausible range -1000000.0 to 1000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N" displayUnit="kN" start="0.0"/>
    <Float64 name="mass" valueReference="48" description="Gross mass from the FDR; 0 means not recorded and selects aircraft_mass. Plausible range 0.0 to 1000000.0 kg; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="kg" start="0.0"/>
    <Float64 name="flap" valueReference="49" description="Flap deflection. Plausible range -0.1 to 1.5707963267948966 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="spoiler" valueReference="50" description="Spoiler deployment, 0 stowed to 1 fully deployed. Plausible range 0.0 to 1.0; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" start="0.0"/>
    <Float64 name="brake_pressure_left" valueReference="51" description="Left brake pressure (reported only; used when brake_pressure_available). Plausible range -1000000.0 to 50000000.0 Pa; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="Pa" displayUnit="psi" start="0.0"/>
    <Float64 name="brake_pressure_right" valueReference="52" description="Right brake pressure (reported only; used when brake_pressure_available). Plausible range -1000000.0 to 50000000.0 Pa; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="Pa" displayUnit="psi" start="0.0"/>
    <Boolean name="brake_pressure_available" valueReference="53" description="True when the recorder supplies brake pressures" causality="input" variability="discrete" start="false"/>
    <Boolean name="on_ground" valueReference="54" description="Air/ground discrete: true on ground (used when on_ground_known)" causality="input" variability="discrete" start="true"/>
    <Boolean name="on_ground_known" valueReference="55" description="True when the air/ground discrete is recorded" causality="input" variability="discrete" start="false"/>
    <Float64 name="height_above_runway" valueReference="56" description="Height of the aerodynamic reference above the runway for ground effect (used when height_above_runway_available). Plausible range -1.0 to 10000.0 m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m" displayUnit="ft" start="0.0"/>
    <Boolean name="height_above_runway_available" valueReference="57" description="True when height_above_runway is measured; otherwise the aircraft file&apos;s on-ground value is used (on airborne frames with runway_pressure_altitude_available, that value plus the pressure altitude above the runway&apos;s)" causality="input" variability="discrete" start="false"/>
    <Float64 name="ext_aero_force_x" valueReference="58" description="External aerodynamic force about the CG, body x (used with use_external_aero). Plausible range -10000000.0 to 10000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N" displayUnit="kN" start="0.0"/>
    <Float64 name="ext_aero_force_y" valueReference="59" description="External aerodynamic force, body y (used with use_external_aero). Plausible range -10000000.0 to 10000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N" displayUnit="kN" start="0.0"/>
    <Float64 name="ext_aero_force_z" valueReference="60" description="External aerodynamic force, body z (used with use_external_aero). Plausible range -10000000.0 to 10000000.0 N; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N" displayUnit="kN" start="0.0"/>
    <Float64 name="ext_aero_moment_x" valueReference="61" description="External aerodynamic moment about the CG, body x (used with use_external_aero). Plausible range -1000000000.0 to 1000000000.0 N.m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N.m" displayUnit="kN.m" start="0.0"/>
    <Float64 name="ext_aero_moment_y" valueReference="62" description="External aerodynamic moment about the CG, body y (used with use_external_aero). Plausible range -1000000000.0 to 1000000000.0 N.m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N.m" displayUnit="kN.m" start="0.0"/>
    <Float64 name="ext_aero_moment_z" valueReference="63" description="External aerodynamic moment about the CG, body z (used with use_external_aero). Plausible range -1000000000.0 to 1000000000.0 N.m; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="N.m" displayUnit="kN.m" start="0.0"/>
    <Boolean name="ext_aero_available" valueReference="64" description="True when the ext_aero_* inputs hold a value this frame (with use_external_aero)" causality="input" variability="discrete" start="false"/>
    <Float64 name="nose_normal_load" valueReference="65" description="Nose gear normal load (runway normal)" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="nose_longitudinal_friction" valueReference="66" description="Nose gear longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="nose_lateral_friction" valueReference="67" description="Nose gear lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="left_normal_load" valueReference="68" description="Left main gear normal load" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="left_longitudinal_friction" valueReference="69" description="Left main gear longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="left_lateral_friction" valueReference="70" description="Left main gear lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="right_normal_load" valueReference="71" description="Right main gear normal load" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="right_longitudinal_friction" valueReference="72" description="Right main gear longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="right_lateral_friction" valueReference="73" description="Right main gear lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="total_normal_load" valueReference="74" description="Total normal load on all gears" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="longitudinal_friction" valueReference="75" description="Total longitudinal friction, positive retarding" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="lateral_friction" valueReference="76" description="Total lateral friction, positive to the right" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="mu_longitudinal" valueReference="77" description="Longitudinal friction over total normal load (0 when not valid)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="mu_lateral" valueReference="78" description="Lateral friction over total normal load (0 when not valid)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="mu_braking" valueReference="79" description="Main-gear braking coefficient: longitudinal friction less nose rolling resistance over main-gear load (0 when not valid)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="mu_sigma" valueReference="80" description="One-sigma uncertainty of mu_longitudinal: accelerometer noise and bias, attitude, differentiated-attitude angular accelerations, mass, lift, drag and thrust factors from the aircraft file&apos;s uncertainty table (0 when not valid)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="valid" valueReference="81" description="True when the estimate is valid (status = 0)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="status" valueReference="82" description="Reasons the estimate is not valid, as bits: 1 warming up, 2 input invalid, 4 airborne, 8 low total load, 16 gear unloaded, 32 low speed, 64 no external aero, 128 a replaced frame in the filter window, 256 frame spacing broke (window restarted)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="estimate_time" valueReference="83" description="Time of the FDR frame the outputs describe: the newest input&apos;s communication point less the filter delay" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Boolean name="override_mass" valueReference="84" description="True: aircraft_mass (if set) replaces mass.mass_kg of the aircraft file; false: the file&apos;s value is used" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="override_cg" valueReference="85" description="True: the aircraft_cg_* parameters that were set replace mass.cg_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="override_inertia" valueReference="86" description="True: the aircraft_ixx/iyy/izz/ixz parameters that were set replace the aircraft file&apos;s; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="override_nose_gear" valueReference="87" description="True: the nose_gear_* parameters that were set replace gear.nose.contact_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="override_left_gear" valueReference="88" description="True: the left_gear_* parameters that were set replace gear.left.contact_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="override_right_gear" valueReference="89" description="True: the right_gear_* parameters that were set replace gear.right.contact_m of the aircraft file; false: the file&apos;s values are used" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="filter_window_duration" valueReference="90" description="Filter window span from oldest to newest frame; frames = duration / fdr_interval + 1, rounded, then up to odd, at least 5 (used when filter_window = 0). 1 s keeps the nose-load noise of twice-differentiated pitch below 0.25 % of the weight from 8 Hz up" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.01" max="10.0" start="1.0"/>
    <Float64 name="min_gear_static_fraction" valueReference="91" description="Minimum quasi-static normal load on each gear, as a fraction of that gear&apos;s static load at the current mass, for a valid estimate" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="elevator" valueReference="92" description="Elevator deflection, positive trailing edge down; enters lift and pitching moment through aero.cl_elevator_per_rad and aero.cm_elevator_per_rad (0 when not recorded). Plausible range -0.7853981633974483 to 0.7853981633974483 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="stabiliser" valueReference="93" description="Horizontal stabiliser incidence, positive leading edge up; enters lift and pitching moment through aero.cl_stabiliser_per_rad and aero.cm_stabiliser_per_rad (0 when not recorded). Plausible range -0.7853981633974483 to 0.7853981633974483 rad; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="mu_braking_sigma" valueReference="94" description="One-sigma uncertainty of mu_braking from the same sources as mu_sigma (0 when not valid)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="max_brake_pressure" valueReference="95" description="Maximum brake pressure of the brake system, for the friction-limited decision from recorded brake pressure (default a 3000 psi system)" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="psi" min="100000.0" max="100000000.0" start="20684000.0"/>
    <Boolean name="antiskid_active" valueReference="96" description="Antiskid active (releasing) discrete (used when antiskid_active_known)" causality="input" variability="discrete" start="false"/>
    <Boolean name="antiskid_active_known" valueReference="97" description="True when the recorder supplies the antiskid-active discrete" causality="input" variability="discrete" start="false"/>
    <Float64 name="wheel_speed_left" valueReference="98" description="Left main-wheel peripheral speed (used when wheel_speeds_available). Plausible range -1.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m/s" displayUnit="kt" start="0.0"/>
    <Float64 name="wheel_speed_right" valueReference="99" description="Right main-wheel peripheral speed (used when wheel_speeds_available). Plausible range -1.0 to 400.0 m/s; outside it the frame is not used (status bit 2, input invalid)" causality="input" variability="discrete" unit="m/s" displayUnit="kt" start="0.0"/>
    <Boolean name="wheel_speeds_available" valueReference="100" description="True when the recorder supplies main-wheel speeds" causality="input" variability="discrete" start="false"/>
    <Boolean name="friction_limited" valueReference="101" description="True when the braking of the described frame was limited by the runway&apos;s friction (antiskid cycling, wheel slip at its limit, or brake pressure near maximum while the deceleration does not follow): mu_braking then measures the runway; false: mu_braking is the friction used, a lower bound" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="friction_limited_evidence" valueReference="102" description="What decided friction_limited: 0 nothing recorded that could tell (not limited), 1 antiskid discrete, 2 wheel slip, 3 brake pressure" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="online_calibration" valueReference="103" description="Calibrate the aircraft model on this flight in real time: fit on the approach and the free roll, freeze at brake application, apply the ground-roll factors to the braking estimate (docs/fmu.md, Real-time calibration). Off by default: the outputs are then the uncalibrated estimate and calibration_state is 0" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="calibration_state" valueReference="104" description="Real-time calibration: 0 off (online_calibration false), 1 collecting the approach, 2 collecting the free roll, 3 frozen (brakes applied: the ground-roll factors are applied to the outputs); in estimate time (the frame estimate_time describes)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="mu_longitudinal_uncalibrated" valueReference="105" description="mu_longitudinal with the aircraft file as it is (equal to mu_longitudinal unless calibration_state = 3)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="mu_braking_uncalibrated" valueReference="106" description="mu_braking with the aircraft file as it is (equal to mu_braking unless calibration_state = 3)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_lift_scale" valueReference="107" description="Approach (airborne) configuration: lift scale (every CL term); the a priori value 1 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_lift_scale_sigma" valueReference="108" description="One-sigma uncertainty of approach_lift_scale (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="approach_lift_scale_status" valueReference="109" description="approach_lift_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_drag_scale" valueReference="110" description="Approach (airborne) configuration: drag scale (every CD term); the a priori value 1 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_drag_scale_sigma" valueReference="111" description="One-sigma uncertainty of approach_drag_scale (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="approach_drag_scale_status" valueReference="112" description="approach_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_thrust_scale" valueReference="113" description="Approach (airborne) configuration: forward thrust scale; the a priori value 1 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_thrust_scale_sigma" valueReference="114" description="One-sigma uncertainty of approach_thrust_scale (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="approach_thrust_scale_status" valueReference="115" description="approach_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_pitch_trim" valueReference="116" description="Approach (airborne) configuration: pitching-moment trim added to cm0; the a priori value 0 until identified; reaches the ground roll through the configuration coupling" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_pitch_trim_sigma" valueReference="117" description="One-sigma uncertainty of approach_pitch_trim (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="approach_pitch_trim_status" valueReference="118" description="approach_pitch_trim: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_accel_bias_x" valueReference="119" description="Approach (airborne) configuration: x accelerometer bias, subtracted from specific_force_x; the a priori value 0 until identified; shared with the ground roll (ground_roll_accel_bias_x)" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Float64 name="approach_accel_bias_x_sigma" valueReference="120" description="One-sigma uncertainty of approach_accel_bias_x (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Int32 name="approach_accel_bias_x_status" valueReference="121" description="approach_accel_bias_x: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="approach_accel_bias_z" valueReference="122" description="Approach (airborne) configuration: z accelerometer bias, subtracted from specific_force_z; the a priori value 0 until identified; shared with the ground roll (ground_roll_accel_bias_z)" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Float64 name="approach_accel_bias_z_sigma" valueReference="123" description="One-sigma uncertainty of approach_accel_bias_z (the aircraft file&apos;s prior while not identified)" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Int32 name="approach_accel_bias_z_status" valueReference="124" description="approach_accel_bias_z: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_drag_scale" valueReference="125" description="Ground roll: drag scale in the ground configuration (every CD term), fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_drag_scale_sigma" valueReference="126" description="One-sigma uncertainty of ground_roll_drag_scale" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="ground_roll_drag_scale_status" valueReference="127" description="ground_roll_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_spoiler_drag_scale" valueReference="128" description="Ground roll: spoiler drag increment&apos;s own scale, additive to the drag scale, fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_spoiler_drag_scale_sigma" valueReference="129" description="One-sigma uncertainty of ground_roll_spoiler_drag_scale" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="ground_roll_spoiler_drag_scale_status" valueReference="130" description="ground_roll_spoiler_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_thrust_scale" valueReference="131" description="Ground roll: forward (idle) thrust scale, fitted on the free roll (the approach&apos;s own is approach_thrust_scale), frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_thrust_scale_sigma" valueReference="132" description="One-sigma uncertainty of ground_roll_thrust_scale" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="ground_roll_thrust_scale_status" valueReference="133" description="ground_roll_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_reverse_thrust_scale" valueReference="134" description="Ground roll: reverse thrust scale, fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_reverse_thrust_scale_sigma" valueReference="135" description="One-sigma uncertainty of ground_roll_reverse_thrust_scale" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="ground_roll_reverse_thrust_scale_status" valueReference="136" description="ground_roll_reverse_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_accel_bias_x" valueReference="137" description="Ground roll: x accelerometer bias, shared by the configurations: fitted on the approach and the free roll together (equal to approach_accel_bias_x), frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Float64 name="ground_roll_accel_bias_x_sigma" valueReference="138" description="One-sigma uncertainty of ground_roll_accel_bias_x" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Int32 name="ground_roll_accel_bias_x_status" valueReference="139" description="ground_roll_accel_bias_x: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_accel_bias_z" valueReference="140" description="Ground roll: z accelerometer bias, shared by the configurations: fitted on the approach and the free roll together (equal to approach_accel_bias_z), frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Float64 name="ground_roll_accel_bias_z_sigma" valueReference="141" description="One-sigma uncertainty of ground_roll_accel_bias_z" causality="output" variability="discrete" initial="calculated" unit="m/s2"/>
    <Int32 name="ground_roll_accel_bias_z_status" valueReference="142" description="ground_roll_accel_bias_z: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_correction" valueReference="143" description="The free roll&apos;s correction of drag less idle thrust (and x bias): the retarding force the ground-roll factors add at the free roll&apos;s mean frame, positive when the file&apos;s drag less thrust was too small; determined even when drag and thrust are not separated" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="ground_roll_correction_sigma" valueReference="144" description="One-sigma uncertainty of ground_roll_correction, from the factors&apos; full covariance" causality="output" variability="discrete" initial="calculated" unit="N" displayUnit="kN"/>
    <Float64 name="runway_pressure_altitude" valueReference="145" description="Pressure altitude of the runway&apos;s touchdown zone (used when runway_pressure_altitude_available): an airborne frame (on_ground_known and on_ground false) without height_above_runway_available then has the height above the runway of the aircraft file&apos;s on-ground value plus max(0, pressure_altitude - runway_pressure_altitude): the approach&apos;s ground effect, and rows for the real-time calibration&apos;s approach fit. From the airport elevation and the QNH, or the recorder&apos;s on-ground pressure altitude at the same airport (docs/fmu.md, Real-time calibration); -1000 m to 6000 m covers every runway at any QNH" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="ft" min="-1000.0" max="6000.0" start="0.0"/>
    <Boolean name="runway_pressure_altitude_available" valueReference="146" description="True when runway_pressure_altitude is given: the approach&apos;s airborne frames without a measured height get one from the pressure altitude; false: they keep the aircraft file&apos;s on-ground value (and the real-time calibration uses no approach rows without height_above_runway_available)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="ground_roll_lift_scale" valueReference="147" description="Ground roll: lift scale (every CL term) in the ground configuration; the free roll does not see it, the approach&apos;s approach_lift_scale reaches it through the configuration coupling (one sigma 5 % apart); frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_lift_scale_sigma" valueReference="148" description="One-sigma uncertainty of ground_roll_lift_scale" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="ground_roll_lift_scale_status" valueReference="149" description="ground_roll_lift_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_pitch_trim" valueReference="150" description="Ground roll: pitching-moment trim added to cm0 in the ground configuration; from the approach&apos;s approach_pitch_trim through the configuration coupling (one sigma 0.008 apart); frozen at brake application and applied to the outputs from calibration_state = 3" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="ground_roll_pitch_trim_sigma" valueReference="151" description="One-sigma uncertainty of ground_roll_pitch_trim" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="ground_roll_pitch_trim_status" valueReference="152" description="ground_roll_pitch_trim: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="65"/>
    <Output valueReference="66"/>
    <Output valueReference="67"/>
    <Output valueReference="68"/>
    <Output valueReference="69"/>
    <Output valueReference="70"/>
    <Output valueReference="71"/>
    <Output valueReference="72"/>
    <Output valueReference="73"/>
    <Output valueReference="74"/>
    <Output valueReference="75"/>
    <Output valueReference="76"/>
    <Output valueReference="77"/>
    <Output valueReference="78"/>
    <Output valueReference="79"/>
    <Output valueReference="80"/>
    <Output valueReference="81"/>
    <Output valueReference="82"/>
    <Output valueReference="83"/>
    <Output valueReference="94"/>
    <Output valueReference="101"/>
    <Output valueReference="102"/>
    <Output valueReference="104"/>
    <Output valueReference="105"/>
    <Output valueReference="106"/>
    <Output valueReference="107"/>
    <Output valueReference="108"/>
    <Output valueReference="109"/>
    <Output valueReference="110"/>
    <Output valueReference="111"/>
    <Output valueReference="112"/>
    <Output valueReference="113"/>
    <Output valueReference="114"/>
    <Output valueReference="115"/>
    <Output valueReference="116"/>
    <Output valueReference="117"/>
    <Output valueReference="118"/>
    <Output valueReference="119"/>
    <Output valueReference="120"/>
    <Output valueReference="121"/>
    <Output valueReference="122"/>
    <Output valueReference="123"/>
    <Output valueReference="124"/>
    <Output valueReference="125"/>
    <Output valueReference="126"/>
    <Output valueReference="127"/>
    <Output valueReference="128"/>
    <Output valueReference="129"/>
    <Output valueReference="130"/>
    <Output valueReference="131"/>
    <Output valueReference="132"/>
    <Output valueReference="133"/>
    <Output valueReference="134"/>
    <Output valueReference="135"/>
    <Output valueReference="136"/>
    <Output valueReference="137"/>
    <Output valueReference="138"/>
    <Output valueReference="139"/>
    <Output valueReference="140"/>
    <Output valueReference="141"/>
    <Output valueReference="142"/>
    <Output valueReference="143"/>
    <Output valueReference="144"/>
    <Output valueReference="147"/>
    <Output valueReference="148"/>
    <Output valueReference="149"/>
    <Output valueReference="150"/>
    <Output valueReference="151"/>
    <Output valueReference="152"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
  </ModelStructure>
</fmiModelDescription>
