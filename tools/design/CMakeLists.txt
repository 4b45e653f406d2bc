# divepilot-design: gain-design calculator (host only; DIVEPILOT_HOST_TOOLS).
add_executable(divepilot-design divepilot_design.cpp)
target_link_libraries(divepilot-design PRIVATE divepilot_firmware divepilot_config divepilot_sim_physics divepilot_cli_checks CLI11::CLI11)
divepilot_warnings(divepilot-design)

# Command-line checks: the Cristi1990 sec. VI example and the documented bad inputs (exit status 2).
add_test(NAME design_cli.Cristi1990SectionVIExample
  COMMAND divepilot-design --a1 0.7 --a2 0.03 --b -0.035 --U0 6 --poles 0,-0.25,-0.27)
set_tests_properties(design_cli.Cristi1990SectionVIExample PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "delta = -5\\.142857143 q \\+ 1\\.071428571 theta.*s   = \\[1, 0\\.52, -0\\.01125\\]")
add_test(NAME design_cli.JsonOutput
  COMMAND divepilot-design --a1 0.7 --a2 0.03 --b -0.035 --U0 6 --poles 0,-0.25,-0.27 --json)
set_tests_properties(design_cli.JsonOutput PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "\"k\": \\[5\\.142857143, -1\\.071428571, 0\\]")
add_test(NAME design_cli.ConfigFile
  COMMAND divepilot-design --config ${CMAKE_SOURCE_DIR}/firmware/app/config/example_autopilot.toml)
set_tests_properties(design_cli.ConfigFile PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "s\\^T b = -0\\.035")
add_test(NAME design_cli.ArxTableI
  COMMAND divepilot-design --arx 1.745,-0.756,-0.001,-0.016 --period 0.1)
set_tests_properties(design_cli.ArxTableI PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "poles \\(z\\^2 - a1 z - a2 = 0\\): 0\\.945, 0\\.8")
# --vehicle: the simulator's REMUS 100 file (308 N buoyancy against 299 N weight, so it is
# trimmed nose-down first) linearised at 1.54 m/s; the plane effectiveness of the pitch row,
# Muud U^2 / (Iyy - Mqdot) = -6.15 * 1.54^2 / (3.45 + 4.88) = -1.75094, does not depend on trim.
# (The neutral-buoyancy eigenvalues, computed by hand, are asserted in tests/unit/sil/linearise_test.)
add_test(NAME design_cli.VehicleLinearisation
  COMMAND divepilot-design --vehicle ${CMAKE_SOURCE_DIR}/sil/vehicles/remus100.toml --speed 1.54)
set_tests_properties(design_cli.VehicleLinearisation PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "b = -1\\.75094 .*\\(trimmed\\)")
add_test(NAME design_cli.VehicleDesignJson
  COMMAND divepilot-design --vehicle ${CMAKE_SOURCE_DIR}/sil/vehicles/remus100.toml --speed 1.54
          --poles 0,-0.4,-0.45 --json)
set_tests_properties(design_cli.VehicleDesignJson PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "\"linearisation\": .*\"design\": .*\"sTb\"")
# --emit-config: the same linearisation as an autopilot configuration's 4-state model table; its
# b(q) = -1.68206 is the coupled heave-pitch inverse mass matrix applied to the fin force and
# moment, not the reduced pitch row's -1.75094.
add_test(NAME design_cli.VehicleEmitConfig
  COMMAND divepilot-design --vehicle ${CMAKE_SOURCE_DIR}/sil/vehicles/remus100.toml --speed 1.54 --emit-config)
set_tests_properties(design_cli.VehicleEmitConfig PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "\\[vehicle\\.heave_pitch_model\\]\na = \\[\n.*b = \\[-?[0-9.e-]+, -1\\.68205[0-9]*, 0, 0\\]\nspeed_m_s = 1\\.54\n")
divepilot_bad_input_tests(design_cli divepilot-design unit
    "EmitConfigWithoutVehicle|--emit-config"
    "EmitConfigWithPoles|--vehicle;${CMAKE_SOURCE_DIR}/sil/vehicles/remus100.toml;--speed;1.54;--emit-config;--poles;0,-0.4,-0.45"
    "NoZeroPole|--poles;-0.1,-0.25,-0.27"
    "NotControllable|--b;0"
    "BadPole|--poles;0,x,-0.27"
    "UnstablePoles|--poles;0,0.2,0.22"
    "UnstableComplexPoles|--poles;0,0.1+0.2i,0.1-0.2i"
    "UnstableObserverPole|--observer-poles;0.5,-2,-3"
    "ObserverPoleAtZero|--observer-poles;0,-2,-3"
    "EmptyPoles|--poles="
    "EmptyMeasured|--measured="
    "TwoPoles|--poles;0,-0.25"
    "Unobservable|--measured;q"
    "NegativeSpeed|--U0;-6"
    "VehicleWithoutSpeed|--vehicle;${CMAKE_SOURCE_DIR}/sil/vehicles/remus100.toml"
    "MissingVehicleFile|--vehicle;/nonexistent.toml;--speed;1.5")
divepilot_version_test(divepilot-design)
