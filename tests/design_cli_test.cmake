# Runs imp_design check as a user would: the shipped configuration passes (exit 0, table and
# JSON), a period beyond the sampled-data limit fails that row (exit 2), bad input exits 2.
file(MAKE_DIRECTORY ${OUT})

execute_process(COMMAND ${EXE} check ${CONFIG} RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "all conditions hold")
  message(FATAL_ERROR "shipped configuration: expected exit 0, got ${rc}:\n${out}${err}")
endif()
foreach(row potential_positive gradient_outward eq33 filter_stable sampled_radius sampled_h_max
            peak_torque)
  if(NOT out MATCHES "${row} [^\n]* pass ")
    message(FATAL_ERROR "row ${row} missing or not passing:\n${out}")
  endif()
endforeach()

execute_process(COMMAND ${EXE} check ${CONFIG} --law sat_pd --json RESULT_VARIABLE rc
  OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\"law\":\"sat_pd\"" OR NOT out MATCHES "\"pass\":true")
  message(FATAL_ERROR "--law sat_pd --json: expected exit 0 and JSON, got ${rc}:\n${out}${err}")
endif()

file(READ ${CONFIG} text)
string(REPLACE "h_s: 0.0025" "h_s: 0.09" text "${text}")
file(WRITE ${OUT}/slow.yaml "${text}")
execute_process(COMMAND ${EXE} check ${OUT}/slow.yaml RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT out MATCHES "sampled_h_max [^\n]* FAIL ")
  message(FATAL_ERROR "h = 90 ms: expected exit 2 with sampled_h_max failing, got ${rc}:\n${out}")
endif()

execute_process(COMMAND ${EXE} check ${CONFIG} --law pid RESULT_VARIABLE rc ERROR_VARIABLE err
  OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "usage error: --law: unknown control law 'pid'")
  message(FATAL_ERROR "bad --law: expected exit 2 naming the law, got ${rc}: ${err}")
endif()
execute_process(COMMAND ${EXE} check ${OUT}/missing.yaml RESULT_VARIABLE rc ERROR_VARIABLE err
  OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "imp_design: ")
  message(FATAL_ERROR "missing file: expected exit 2, got ${rc}: ${err}")
endif()

# imp_design sweep: a short study writes its CSV, JSON and Pareto plot (exit 0); a bad study file
# is refused at its line and column (exit 2).
file(WRITE ${OUT}/study.yaml "config: ${CONFIG}\nduration_s: 1.0\ncheck: false\n"
  "laws: [pd, tanhd]\ngains: {Kv: [40, 60]}\n")
execute_process(COMMAND ${EXE} sweep ${OUT}/study.yaml --out ${OUT}/sweep --threads 2 --progress
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/sweep/sweep.csv OR NOT EXISTS ${OUT}/sweep/sweep.json
   OR NOT EXISTS ${OUT}/sweep/pareto.png OR NOT err MATCHES "4/4 100 %")
  message(FATAL_ERROR "sweep: expected exit 0, CSV, JSON, PNG and a progress bar, got ${rc}:\n"
    "${out}${err}")
endif()
file(WRITE ${OUT}/bad_study.yaml "config: ${CONFIG}\nlaws: [pd]\nuncertain:\n"
  "  wall_x_m: {uniform: [0.99, 0.97]}\n")
execute_process(COMMAND ${EXE} sweep ${OUT}/bad_study.yaml --out ${OUT}/bad RESULT_VARIABLE rc
  ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad_study.yaml:4:[0-9]+: .*wall_x_m.*low <= high")
  message(FATAL_ERROR "bad study: expected exit 2 naming bad_study.yaml:4:col, got ${rc}: ${err}")
endif()
