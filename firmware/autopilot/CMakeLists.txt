target_sources(divepilot_firmware PRIVATE
  autopilot.cpp
  mode_manager.cpp
  observer_bank.cpp
  # The failsafe policy lives in safety/ (it is a safety decision) but is listed here so that
  # safety/CMakeLists.txt stays the health monitor's (one owner per file while issue 7 is built).
  ../safety/failsafe_policy.cpp
)
