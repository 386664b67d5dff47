# cmake -DBUILD_DIR=... -DTEMPLATE_DIR=... -DWORK_DIR=... -DCXX_COMPILER=... -P template_test.cmake
# The system shall let a third party build a plugin against the installed SDK with
# find_package(hdisim) + hdisim_add_plugin(), load it from a config's search path,
# and evaluate it with the installed hdisim.

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  set(step_out "${out}" PARENT_SCOPE)
endfunction()

# CMake compares decimal numbers as doubles in if(LESS/GREATER).
function(expect_between what value lo hi)
  if(NOT value MATCHES "^[-+0-9.eE]+$" OR value LESS lo OR value GREATER hi)
    message(FATAL_ERROR "${what}: got '${value}', expected a number in [${lo}, ${hi}]")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/hdisim lib/cmake/hdisim/hdisimConfig.cmake lib/cmake/hdisim/hdisimConfigVersion.cmake
          lib/cmake/hdisim/HdisimPlugin.cmake lib/cmake/hdisim/hdisimTargets.cmake include/hdisim/slip_model.hpp
          include/hdisim/plugin.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install did not produce ${f}")
  endif()
endforeach()

run_step("configure the template" ${CMAKE_COMMAND} -S ${TEMPLATE_DIR} -B ${WORK_DIR}/template-build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
run_step("build the template" ${CMAKE_COMMAND} --build ${WORK_DIR}/template-build)
foreach(lib libkn_polynomial.so libstribeck_friction.so)
  if(NOT EXISTS ${WORK_DIR}/template-build/${lib})
    message(FATAL_ERROR "the template did not build ${lib}")
  endif()
endforeach()

set(hdisim ${prefix}/bin/hdisim)
# The installed hdisim finds libhdisim_sdk through its RPATH and its built-in
# plugins next to itself, not in the build tree.
run_step("hdisim plugins" ${hdisim} plugins --kind suspension)
if(NOT step_out MATCHES "library: ${prefix}/lib/hdisim/plugins/libhdisim_suspension_linear.so")
  message(FATAL_ERROR "installed hdisim did not load its installed built-in plugins:\n${step_out}")
endif()

# search_path relative to the config file.
file(WRITE ${WORK_DIR}/run.toml "[plugins]\nsearch_path = [\"template-build\"]\n\n[slip]\nmodel = \"kn_polynomial\"\na = 6.0\n")
run_step("hdisim check" ${hdisim} check ${WORK_DIR}/run.toml)
if(NOT step_out MATCHES "^${WORK_DIR}/run.toml: ok\nplugins: slip=kn_polynomial suspension=linear ")
  message(FATAL_ERROR "unexpected check output:\n${step_out}")
endif()

# The plugin's declared parameters are enforced for it like for a built-in one.
execute_process(COMMAND ${hdisim} check ${WORK_DIR}/run.toml --set slip.c=1 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "--set slip.c=1: error: \\[slip\\] unknown key 'c'; did you mean 'a'\\? valid keys: a, b, model")
  message(FATAL_ERROR "expected an unknown-key error (exit 1), got exit ${rc}:\n${err}")
endif()

run_step("hdisim inspect" ${hdisim} inspect slip kn_polynomial --D 1 --plugin-path ${WORK_DIR}/template-build)
if(NOT step_out MATCHES "^D,Qp,Qbar\n1,([^,]+),([^\n]+)\n$")
  message(FATAL_ERROR "unexpected inspect output:\n${step_out}")
endif()
# Qbar(1) = 1 + 6 (sqrt(pi)/2) + 6 (pi/4) = 11.0298; Qp = Qbar / 6.
expect_between("Qbar(1)" "${CMAKE_MATCH_2}" 11.0297 11.0299)
expect_between("Qp(1)" "${CMAKE_MATCH_1}" 1.83828 1.83832)

run_step("hdisim inspect --set" ${hdisim} inspect slip kn_polynomial --D 0.5,2 --set a=0 --set b=4
  --plugin-path ${WORK_DIR}/template-build)
# b Kn^2 with Kn = sqrt(pi)/2 / D: 4 pi/4/0.25 = 4 pi at D = 0.5, pi/4 at D = 2.
if(NOT step_out MATCHES "^D,Qp,Qbar\n0.5,[^,]+,([^\n]+)\n2,[^,]+,([^\n]+)\n$")
  message(FATAL_ERROR "unexpected inspect output:\n${step_out}")
endif()
expect_between("Qbar(0.5; a=0, b=4)" "${CMAKE_MATCH_1}" 13.56636 13.56638)
expect_between("Qbar(2; a=0, b=4)" "${CMAKE_MATCH_2}" 1.785397 1.785399)

# The friction example swapped in by a config (its traction values are checked by
# SdkTemplate.FrictionTractionThroughConfigSearchPath).
file(WRITE ${WORK_DIR}/friction.toml "[plugins]\nsearch_path = [\"template-build\"]\n\n[friction]\nmodel = \"stribeck\"\nstribeck_speed_m_s = 10.0\n")
run_step("hdisim check (friction)" ${hdisim} check ${WORK_DIR}/friction.toml)
if(NOT step_out MATCHES "^${WORK_DIR}/friction.toml: ok\nplugins: .* friction=stribeck ")
  message(FATAL_ERROR "unexpected check output:\n${step_out}")
endif()
execute_process(COMMAND ${hdisim} check ${WORK_DIR}/friction.toml --set friction.stribeck_speed_m_s=0
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "\\[friction\\] stribeck_speed_m_s: expected a value > 0, got 0")
  message(FATAL_ERROR "expected a range error (exit 1), got exit ${rc}:\n${err}")
endif()
# The friction law on its own through the installed hdisim, as docs/plugin-guide.md §7
# tells plugin authors: mu(20 m/s) = 0.3 + 0.2 exp(-2) = 0.3270671 at 2 MPa, opposing
# the slider's sliding at -20 m/s.
run_step("hdisim inspect friction" ${hdisim} inspect friction stribeck --p 2e6 --vx -20 --set stribeck_speed_m_s=10
  --plugin-path ${WORK_DIR}/template-build)
if(NOT step_out MATCHES "^p_Pa,vx_m_s,vy_m_s,tx_Pa,ty_Pa\n2e[+]06,-20,0,([^,]+),0\n$")
  message(FATAL_ERROR "unexpected inspect friction output:\n${step_out}")
endif()
expect_between("tx(2 MPa, -20 m/s)" "${CMAKE_MATCH_1}" 654134.0 654134.3)
message(STATUS "template plugins built out of tree, loaded and evaluated: Qbar(1) = 11.0298, friction=stribeck, "
               "tx = ${CMAKE_MATCH_1} Pa")
