# Exported symbols of libhunting.so (tests/symbols/check.cmake): only hunting_*
# functions, each under the version node the symbol ledger abi/ledger.txt gives
# it; exactly the functions declared HUNTING_API in include/hunting/*.h (their
# header per function is written to tests/symbols-ledger.txt in the build
# tree); and SONAME libhunting.so.<major>.

if(NOT CMAKE_NM OR NOT CMAKE_READELF)
  find_program(CMAKE_NM nm)
  find_program(CMAKE_READELF readelf)
endif()

get_target_property(_hunting_type hunting TYPE)
if(NOT _hunting_type STREQUAL "SHARED_LIBRARY")
  # -DBUILD_SHARED_LIBS=OFF: no libhunting.so; the archive's symbols are checked
  # by the static consumer tests (tests/consumer.cmake).
  message(STATUS "symbols_exported test: skipped (static-only build)")
elseif(CMAKE_NM AND CMAKE_READELF)
  add_test(NAME symbols_exported
    COMMAND ${CMAKE_COMMAND}
            "-DLIB=$<TARGET_FILE:hunting>"
            "-DLINKER_FILE=$<TARGET_LINKER_FILE:hunting>"
            "-DNM=${CMAKE_NM}"
            "-DREADELF=${CMAKE_READELF}"
            "-DHEADERS_DIR=${PROJECT_SOURCE_DIR}/include/hunting"
            "-DMAP=${HUNTING_VERSION_SCRIPT}"
            "-DLEDGER=${HUNTING_LEDGER}"
            "-DLEDGER_CMAKE=${PROJECT_SOURCE_DIR}/cmake/ledger.cmake"
            "-DSONAME=libhunting.so.${PROJECT_VERSION_MAJOR}"
            "-DLEDGER_OUT=${CMAKE_CURRENT_BINARY_DIR}/symbols-ledger.txt"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/symbols/check.cmake")
  set_tests_properties(symbols_exported PROPERTIES LABELS "packaging;abi" TIMEOUT 60)
else()
  message(STATUS "symbols_exported test: skipped (nm or readelf not found)")
endif()
unset(_hunting_type)
