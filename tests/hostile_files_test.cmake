# Issue 18, rows 5 and 6: every reader of recordings and configurations, run as a user would,
# refuses a directory, /dev/zero, a FIFO and a file beyond its size limit with exit status 2 and
# a message naming the path and the reason, at once: no abort (exit 134 was an uncaught
# std::ios_base::failure), no endless read, no wait on a FIFO (each run has a timeout).
# BIN: the build's bin directory; CONFIG: the shipped configuration; OUT: a scratch directory.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/a_directory)
execute_process(COMMAND mkfifo ${OUT}/fifo RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mkfifo failed")
endif()
# Sparse files: no disk is used for the sizes beyond the limits (4 GiB recording, 1 MiB config).
file(TOUCH ${OUT}/huge.mcap ${OUT}/huge.yaml)
execute_process(COMMAND truncate -s 4294967297 ${OUT}/huge.mcap)
execute_process(COMMAND truncate -s 1048577 ${OUT}/huge.yaml)

set(failures "")
# Runs the command in ARGN (with @ standing for the hostile path) and checks exit 2 and the
# message "<path>: <reason>".
function(expect_refusal path reason)
  string(REPLACE "@" "${path}" command "${ARGN}")
  execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 30)
  string(FIND "${out}${err}" "${path}: ${reason}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    string(REPLACE ";" " " shown "${command}")
    set(failures "${failures}\n${shown}: exit ${rc}, expected 2 and '${path}: ${reason}': ${err}${out}"
        PARENT_SCOPE)
  endif()
endfunction()

set(recording_readers
  "${BIN}/imp_mcap,info,@"
  "${BIN}/imp_mcap,recover,@,${OUT}/recovered.mcap"
  "${BIN}/imp_replay,--config,${CONFIG},--input,@,--fast"
  "${BIN}/imp_report,--no-figures,--config,${CONFIG},--out,${OUT}/report,@")
set(config_readers
  "${BIN}/imp_reproduce,--config,@"
  "${BIN}/imp_plant,--config,@"
  "${BIN}/imp_impedance_controller,--config,${CONFIG},--qos,@"
  "${BIN}/imp_report,--no-figures,--config,@,${OUT}/none.mcap")
foreach(reader IN LISTS recording_readers config_readers)
  string(REPLACE "," ";" reader "${reader}")
  expect_refusal(/dev/zero "not a regular file (a device)" ${reader})
  expect_refusal(${OUT}/fifo "not a regular file (a FIFO)" ${reader})
endforeach()
foreach(reader IN LISTS recording_readers)
  string(REPLACE "," ";" reader "${reader}")
  expect_refusal(${OUT}/huge.mcap "4294967297 bytes, larger than the limit of 4 GiB" ${reader})
endforeach()
foreach(reader IN LISTS config_readers)
  string(REPLACE "," ";" reader "${reader}")
  expect_refusal(${OUT}/a_directory "not a regular file (a directory)" ${reader})
  expect_refusal(${OUT}/huge.yaml "1048577 bytes, larger than the limit of 1 MiB" ${reader})
endforeach()
# A directory: imp_report reads the recordings in it (none here); the others refuse it.
list(REMOVE_AT recording_readers 3)
foreach(reader IN LISTS recording_readers)
  string(REPLACE "," ";" reader "${reader}")
  expect_refusal(${OUT}/a_directory "not a regular file (a directory)" ${reader})
endforeach()
expect_refusal(${OUT}/a_directory "directory holds no .mcap recording"
               ${BIN}/imp_report --no-figures --config ${CONFIG} @)

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "hostile files not refused cleanly:${failures}")
endif()
message(STATUS "every reader refused every hostile file with exit 2")
