# tools/quickstart.sh on a machine where nothing is installed, without
# touching this one: stub dpkg-query (every package missing), apt-get and sudo
# (which would record that they ran) in a directory put first on PATH.
#   cmake -DSCRIPT=tools/quickstart.sh -DWORK=dir -DSH=/bin/sh -P quickstart_check.cmake
foreach(v SCRIPT WORK SH)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "quickstart_check.cmake: ${v} is not set")
  endif()
endforeach()
set(stubs "${WORK}/quickstart-stubs")
file(REMOVE_RECURSE "${stubs}")
file(MAKE_DIRECTORY "${stubs}")
file(WRITE "${stubs}/dpkg-query" "#!/bin/sh\nexit 1\n")
file(WRITE "${stubs}/apt-get" "#!/bin/sh\necho \"apt-get $*\" >> '${stubs}/ran'\nexit 0\n")
file(WRITE "${stubs}/sudo" "#!/bin/sh\necho \"sudo $*\" >> '${stubs}/ran'\nexit 0\n")
foreach(f dpkg-query apt-get sudo)
  file(CHMOD "${stubs}/${f}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
endforeach()

# 1. HUNTING_NO_INSTALL=1: report, fail, install nothing.
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PATH=${stubs}:$ENV{PATH}" HUNTING_NO_INSTALL=1
                        ${SH} ${SCRIPT} deps
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "HUNTING_NO_INSTALL=1 with packages missing: exit ${code}, not 1\n${out}${err}")
endif()
if(NOT err MATCHES "missing required packages: build-essential cmake pkg-config liblapacke-dev libopenblas-dev libcmocka-dev libcairo2-dev fonts-dejavu-core libjansson-dev abigail-tools\n")
  message(FATAL_ERROR "HUNTING_NO_INSTALL=1: the missing packages are not named:\n${err}")
endif()
if(NOT out MATCHES "missing optional packages .some tests are skipped without them.: poppler-utils librsvg2-bin")
  message(FATAL_ERROR "HUNTING_NO_INSTALL=1: the optional packages are not named:\n${out}")
endif()
if(EXISTS "${stubs}/ran")
  file(READ "${stubs}/ran" ran)
  message(FATAL_ERROR "HUNTING_NO_INSTALL=1 still ran: ${ran}")
endif()

# 2. Without it: the packages are named BEFORE apt-get runs, abigail-tools among them.
execute_process(COMMAND ${CMAKE_COMMAND} -E env "PATH=${stubs}:$ENV{PATH}" HUNTING_NO_INSTALL=0
                        ${SH} ${SCRIPT} deps
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "deps with the stubs: exit ${code}\n${out}${err}")
endif()
if(NOT out MATCHES "will install these Debian packages with apt-get .HUNTING_NO_INSTALL=1 to install\n==> nothing.: build-essential [^\n]*abigail-tools poppler-utils librsvg2-bin python3-numpy python3-matplotlib python3-pytest\n.*apt-get install -y --no-install-recommends")
  message(FATAL_ERROR "the packages are not announced before apt-get:\n${out}")
endif()
if(NOT EXISTS "${stubs}/ran")
  message(FATAL_ERROR "apt-get was not run:\n${out}")
endif()
file(READ "${stubs}/ran" ran)
if(NOT ran MATCHES "install -y --no-install-recommends build-essential [^\n]*abigail-tools")
  message(FATAL_ERROR "apt-get install did not get the packages: ${ran}")
endif()
file(REMOVE_RECURSE "${stubs}")
message(STATUS "ok: quickstart names, installs, and honours HUNTING_NO_INSTALL=1")
