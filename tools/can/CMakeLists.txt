# divepilot-dbc: DBC export and bus-load report from the one message table in hal/can.
add_executable(divepilot-dbc divepilot_dbc.cpp)
target_link_libraries(divepilot-dbc PRIVATE divepilot_hal_dbc divepilot_cli_checks CLI11::CLI11)
divepilot_warnings(divepilot-dbc)

# The tool's own check of the committed file (the unit test test_hal.Dbc checks the same from the library).
add_test(NAME divepilot-dbc.check COMMAND divepilot-dbc --check "${CMAKE_SOURCE_DIR}/tools/can/divepilot.dbc")
set_tests_properties(divepilot-dbc.check PROPERTIES LABELS unit)
divepilot_bad_input_tests(dbc_cli divepilot-dbc unit
    "UnknownOption|--bogus"
    "NaNBitrate|--bitrate;nan"
    "InfiniteBitrate|--bitrate;inf"
    "BitrateAboveClassicCan|--bitrate;2000000"
    "ZeroCycleRate|--cycle-hz;0"
    "TextCycleRate|--cycle-hz;fifty"
    "MissingValue|--out")
divepilot_version_test(divepilot-dbc)
