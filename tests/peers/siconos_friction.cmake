# Siconos's runs against rbhd (docs/peers.md §4): the event-driven scheme with rbhd's scleronomous
# relations dates both impacts of the tilted bar at rounding level; Moreau–Jean with a FrictionContact
# finds the block's slip-to-stick on the incline within one step after rbhd's, with contact forces that
# pass compare's checks; the event-driven scheme
# refuses friction (Siconos 4.4's LsodarOSI has none) with a message.
# cmake -DRBHD=… -DSICONOS=… -DDIR=… -P siconos_friction.cmake
execute_process(COMMAND ${RBHD} scenarios export ${DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rbhd scenarios export ${DIR}: exit code ${rc}")
endif()

function(run_and_compare scenario model method h out_var)
  execute_process(COMMAND ${SICONOS} ${DIR}/${scenario}.json --method ${method} --h ${h} OUTPUT_FILE ${DIR}/${scenario}_siconos.csv
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rbhd_siconos ${scenario} --method ${method}: exit code ${rc}: ${err}")
  endif()
  execute_process(COMMAND ${RBHD} compare ${DIR}/models/${model} ${DIR}/${scenario}_siconos.csv --gap-tol 1e-6 --vel-tol 1e-6 --json ${ARGN}
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT (rc EQUAL 0 OR rc EQUAL 1))
    message(FATAL_ERROR "rbhd compare ${scenario}: exit code ${rc}: ${out}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(absolute value out_var)
  if(value MATCHES "^-")
    string(SUBSTRING "${value}" 1 -1 value)
  endif()
  set(${out_var} "${value}" PARENT_SCOPE)
endfunction()

# The tilted bar, event-driven (LsodarOSI), its gaps y ∓ l sin θ a LagrangianScleronomousR: both impacts.
run_and_compare(bar_drop_tilted bar.json event 0.001 out)
string(JSON n LENGTH "${out}" events)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "the tilted bar: ${n} reference events, expected 2: ${out}")
endif()
foreach(i 0 1)
  string(JSON missing GET "${out}" events ${i} missing)
  string(JSON dt GET "${out}" events ${i} dt)
  absolute("${dt}" dt)
  message(STATUS "Siconos event-driven, tilted bar: impact ${i} dt ${dt}")
  if(NOT missing STREQUAL "OFF" OR NOT dt LESS 1e-12)
    message(FATAL_ERROR "the tilted bar's impact ${i}: missing ${missing}, |dt| ${dt}: ${out}")
  endif()
endforeach()

# The block sliding to a stop on the incline, Moreau–Jean h = 1e-3 with a 2-D FrictionContact.
run_and_compare(incline_slide_to_stick incline.json moreau 0.001 out)
string(JSON missing GET "${out}" events 0 missing)
string(JSON cause GET "${out}" events 0 cause)
string(JSON dt GET "${out}" events 0 dt)
message(STATUS "Siconos Moreau-Jean h 1e-3, incline: ${cause} dt ${dt}")
if(NOT missing STREQUAL "OFF" OR NOT cause STREQUAL "slip_to_stick" OR NOT (dt GREATER 0 AND dt LESS 1e-3))
  message(FATAL_ERROR "the incline's slip_to_stick: missing ${missing}, dt ${dt} (expected within one step after rbhd's): ${out}")
endif()
# Its lambda_ columns (the step's percussion over h) are inside the cone and oppose the sliding.
string(JSON forces LENGTH "${out}" force_violations)
if(NOT forces EQUAL 0)
  message(FATAL_ERROR "the incline's contact forces: ${forces} violations: ${out}")
endif()

# Friction in the event-driven scheme: refused, exit code 2, naming the reason.
execute_process(COMMAND ${SICONOS} ${DIR}/incline_slide_to_stick.json --method event OUTPUT_QUIET RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no friction")
  message(FATAL_ERROR "rbhd_siconos --method event on a frictional scene: exit code ${rc}, ${err}")
endif()
