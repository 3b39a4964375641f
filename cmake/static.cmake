# The static libhunting.a, made from the same objects as the shared library
# (hunting_objects), included by lib/CMakeLists.txt.
#
#   hunting_add_static_library(<target>)
#
# defines the STATIC library <target> (file libhunting.a) whose only member is
# ONE relocatable object, prelinked from all objects of hunting_objects:
#
#   ld -r -o libhunting.o.tmp <objects of hunting_objects>
#   objcopy --localize-hidden --wildcard --keep-global-symbols=<ledger list> \
#           libhunting.o.tmp libhunting.o
#
# After the partial link every cross-file reference inside the library is
# already resolved, so the internal functions (hx_*, hidden visibility, not
# HUNTING_API) can be made local.  What stays global is what the shared library
# exports: the functions of the symbol ledger abi/ledger.txt (cmake/ledger.cmake).  A
# program linked with libhunting.a therefore sees no symbol of the library but
# the public API: it may define a function named like an internal one without
# a clash (a "multiple definition" error or, worse, a silent interposition), and
# cannot call an internal function by accident.  Undefined references (LAPACKE,
# OpenBLAS, libm, pthread) stay undefined; the target's link interface carries
# them (the caller links it PRIVATE to LAPACKE, OpenBLAS, Threads and m, which
# a static library turns into $<LINK_ONLY:...> of its interface), and
# so do hunting.pc (Requires.private, Libs.private) and the exported CMake
# target.  tests/consumer.cmake checks the archive with nm and links programs
# that define a function with the name of an internal one.
#
# Needs a GNU-compatible `ld -r` (CMAKE_LINKER) and objcopy (CMAKE_OBJCOPY).

function(hunting_add_static_library name)
  foreach(tool CMAKE_LINKER CMAKE_OBJCOPY)
    if(NOT ${tool})
      message(FATAL_ERROR "static libhunting: ${tool} not found (a partial link and "
                          "objcopy are needed to hide the internal symbols)")
    endif()
  endforeach()
  # The archive's one member is called libhunting.o (ar stores the base name).
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/${name}-prelink")
  set(obj "${dir}/libhunting.o")
  add_custom_command(OUTPUT "${obj}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${dir}"
    COMMAND "${CMAKE_LINKER}" -r -o "${obj}.tmp" "$<TARGET_OBJECTS:hunting_objects>"
    COMMAND "${CMAKE_OBJCOPY}" --localize-hidden --wildcard
            "--keep-global-symbols=${HUNTING_KEEP_LIST}" "${obj}.tmp" "${obj}"
    COMMAND "${CMAKE_COMMAND}" -E rm -f "${obj}.tmp"
    DEPENDS "$<TARGET_OBJECTS:hunting_objects>" "${HUNTING_KEEP_LIST}"
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Prelinking libhunting.a (only the ledger's hunting_* stay global)")
  set_source_files_properties("${obj}" PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  add_library(${name} STATIC "${obj}")
  add_dependencies(${name} hunting_objects)
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE C OUTPUT_NAME hunting)
  # (include directories and link dependencies: set by the caller)
endfunction()

# The options.  -DBUILD_SHARED_LIBS=OFF makes `hunting` (hunting::hunting)
# itself the static library and builds no libhunting.so.  Otherwise (also when
# BUILD_SHARED_LIBS is not set at all: it is only read here, not defined, so
# other untyped add_library() calls keep CMake's default) the shared library
# is `hunting` and, unless HUNTING_BUILD_STATIC=OFF, libhunting.a is built next
# to it as `hunting_static` (hunting::hunting_static) from the same objects (a
# partial link and an archive: no second compilation).
if(NOT DEFINED BUILD_SHARED_LIBS OR BUILD_SHARED_LIBS)
  set(HUNTING_LIBRARY_SHARED ON)
else()
  set(HUNTING_LIBRARY_SHARED OFF)
endif()
option(HUNTING_BUILD_STATIC
       "Next to the shared library, also build and install the static libhunting.a" ON)
