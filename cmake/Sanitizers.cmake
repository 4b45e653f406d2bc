# DIVEPILOT_SANITIZERS: a list such as "address;undefined" (the asan preset) applied to every
# target. Undefined behaviour aborts the test instead of printing and carrying on.
set(DIVEPILOT_SANITIZERS "" CACHE STRING "Sanitizers for all targets, e.g. address;undefined")
if(DIVEPILOT_SANITIZERS)
  list(JOIN DIVEPILOT_SANITIZERS "," _san)
  add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${_san})
endif()
