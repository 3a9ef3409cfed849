# One exact-text error case: runs `toyrun ARGS` in tests/errors/cases and compares its stderr
# with cases/NAME.expect byte for byte and its exit code with the manifest's.
# -DTOYRUN=... -DCASES=<tests/errors> -DNAME=... -DWORK=<scratch folder>
file(READ "${CASES}/cases.json" doc)
string(JSON n LENGTH "${doc}" cases)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${doc}" cases ${i} name)
  if(name STREQUAL NAME)
    string(JSON args GET "${doc}" cases ${i} args)
    string(JSON code GET "${doc}" cases ${i} exit)
  endif()
endforeach()
if(NOT DEFINED args)
  message(FATAL_ERROR "no case ${NAME} in ${CASES}/cases.json")
endif()
separate_arguments(argv UNIX_COMMAND "${args}")
# Outputs go to the scratch folder: "-o out.png" is rewritten to a path there.
list(TRANSFORM argv REPLACE "^out\\.png$" "${WORK}/${NAME}.png")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${TOYRUN}" ${argv} WORKING_DIRECTORY "${CASES}/cases"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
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
