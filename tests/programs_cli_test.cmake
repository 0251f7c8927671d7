# Runs every program of the build (PROGRAMS: their paths, comma-separated) with --version,
# --help and an unknown option, and checks the answers Imp::cli gives (components/cli): the
# version line and exit 0, help and exit 0, "NAME: usage error: ..." + "Run 'NAME --help' for the
# options." and exit 2. Every program is tried; the failures are listed together.
string(REPLACE "," ";" programs "${PROGRAMS}")
list(LENGTH programs count)
if(count LESS 1)
  message(FATAL_ERROR "no programs given")
endif()
set(failures "")
foreach(exe ${programs})
  get_filename_component(name ${exe} NAME)
  if(NOT EXISTS ${exe})
    string(APPEND failures "\n${name}: not built (${exe})")
    continue()
  endif()

  execute_process(COMMAND ${exe} --version RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 30)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "^${name} ${VERSION} \\(git [^)\n]+\\)\n$")
    string(APPEND failures "\n${name} --version: exit ${rc}, stdout '${out}', stderr '${err}'")
  endif()

  execute_process(COMMAND ${exe} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 30)
  if(NOT rc EQUAL 0 OR out STREQUAL "")
    string(APPEND failures "\n${name} --help: exit ${rc}, stderr '${err}'")
  endif()

  execute_process(COMMAND ${exe} --no-such-option RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 30)
  string(FIND "${err}" "${name}: usage error: " at_what)
  string(FIND "${err}" "\nRun '${name} --help' for the options.\n" at_hint)
  string(FIND "${err}" "--no-such-option" at_option)
  if(NOT rc EQUAL 2 OR at_what EQUAL -1 OR at_hint EQUAL -1 OR at_option EQUAL -1)
    string(APPEND failures "\n${name} --no-such-option: exit ${rc}, stderr '${err}'")
  endif()
endforeach()
if(NOT failures STREQUAL "")
  message(FATAL_ERROR "programs without the common command line (components/cli):${failures}")
endif()
message(STATUS "${count} programs answer --version, --help and a usage error alike")
