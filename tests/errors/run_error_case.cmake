# One exact-text error case: runs `toyrun ARGS` in tests/errors/cases and compares its stderr
# with cases/NAME.expect byte for byte and its exit code with the manifest's.
# -DTOYRUN=... -DCASES=<tests/errors> -DNAME=... -DWORK=<scratch folder>
cmake_policy(SET CMP0007 NEW)  # lists keep empty elements: an empty argument
file(READ "${CASES}/cases.json" doc)
string(JSON n LENGTH "${doc}" cases)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${doc}" cases ${i} name)
  if(name STREQUAL NAME)
    string(JSON args GET "${doc}" cases ${i} args)
    string(JSON code GET "${doc}" cases ${i} exit)
    # "env": ["VAR=value", ...]: run with these set and the CI shard variables of the machine
    # running the test unset (--shard auto reads them).
    string(JSON env_count ERROR_VARIABLE no_env LENGTH "${doc}" cases ${i} env)
    if(NOT no_env)
      set(env_prefix "${CMAKE_COMMAND}" -E env)
      foreach(var CI_NODE_INDEX CI_NODE_TOTAL JOB_COMPLETION_INDEX SLURM_ARRAY_TASK_ID
                  SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_STEP)
        list(APPEND env_prefix --unset=${var})
      endforeach()
      if(env_count GREATER 0)
        math(EXPR env_last "${env_count} - 1")
        foreach(e RANGE ${env_last})
          string(JSON value GET "${doc}" cases ${i} env ${e})
          list(APPEND env_prefix "${value}")
        endforeach()
      endif()
    endif()
  endif()
endforeach()
if(NOT DEFINED args)
  message(FATAL_ERROR "no case ${NAME} in ${CASES}/cases.json")
endif()
separate_arguments(argv UNIX_COMMAND "${args}")
# Outputs go to the scratch folder: "-o out.png" and "-o out.json" are rewritten to paths there.
list(TRANSFORM argv REPLACE "^out\\.png$" "${WORK}/${NAME}.png")
list(TRANSFORM argv REPLACE "^out\\.json$" "${WORK}/${NAME}.json")
file(MAKE_DIRECTORY "${WORK}")
# The command spelled out quoted, so that an empty argument ('' in args: --shard '') is passed
# (an unquoted ${argv} drops empty elements).
set(command "")
foreach(a IN LISTS env_prefix ITEMS "${TOYRUN}" LISTS argv)
  string(REGEX REPLACE "([\\\"$])" "\\\\\\1" a "${a}")
  string(APPEND command " \"${a}\"")
endforeach()
cmake_language(EVAL CODE "execute_process(COMMAND ${command} WORKING_DIRECTORY \"${CASES}/cases\"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)")
# Paths the CLI made absolute (channel files) read as relative to cases/, on any machine.
string(REPLACE "${CASES}/cases/" "" err "${err}")
file(READ "${CASES}/cases/${NAME}.expect" expected)
if(NOT rc STREQUAL code)
  message(FATAL_ERROR "toyrun ${args}: exit code ${rc}, expected ${code}\nstderr:\n${err}")
endif()
if(NOT err STREQUAL expected)
  file(WRITE "${WORK}/${NAME}.actual" "${err}")
  message(FATAL_ERROR "toyrun ${args}: stderr differs from ${NAME}.expect\n--- expected\n"
                      "${expected}--- actual (${WORK}/${NAME}.actual)\n${err}")
endif()
