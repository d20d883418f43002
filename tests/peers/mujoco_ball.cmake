# MuJoCo's run of the ball drop against rbhd (docs/peers.md §2, the MuJoCo walkthrough): compare must
# find MuJoCo's impact, date it off rbhd's by a fraction of a step or a few, and measure its penetration.
# cmake -DRBHD=… -DMUJOCO=… -DDIR=… -P mujoco_ball.cmake
execute_process(COMMAND ${RBHD} scenarios export ${DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rbhd scenarios export ${DIR}: exit code ${rc}")
endif()
execute_process(COMMAND ${MUJOCO} ${DIR}/ball_drop.json --dt 0.001 OUTPUT_FILE ${DIR}/ball_mujoco.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rbhd_mujoco: exit code ${rc}: ${err}")
endif()
execute_process(COMMAND ${RBHD} compare ${DIR}/models/ball.json ${DIR}/ball_mujoco.csv --gap-tol 1e-3 --vel-tol 1e-2 --json
                OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1)  # MuJoCo's soft contact differs from the plastic impact: exit code 1, "differs"
  message(FATAL_ERROR "rbhd compare: exit code ${rc} (expected 1, differs): ${out}${err}")
endif()
string(JSON verdict GET "${out}" verdict)
string(JSON missing GET "${out}" events 0 missing)
string(JSON dt GET "${out}" events 0 dt)
string(JSON depth GET "${out}" max_penetration depth)
message(STATUS "MuJoCo ball drop (dt 1e-3): verdict ${verdict}, impact dt ${dt}, penetration ${depth}")
if(NOT verdict STREQUAL "differs" OR NOT missing STREQUAL "OFF")
  message(FATAL_ERROR "expected a matched impact and 'differs': ${out}")
endif()
# The impact is dated within two steps of rbhd's, yet not at rounding level; the ball sinks into the floor.
if(dt MATCHES "^-")
  string(SUBSTRING "${dt}" 1 -1 dt)
endif()
if(NOT (dt GREATER 1e-7 AND dt LESS 2e-3) OR NOT (depth GREATER 1e-6 AND depth LESS 0.1))
  message(FATAL_ERROR "impact offset ${dt} or penetration ${depth} out of the expected range: ${out}")
endif()
