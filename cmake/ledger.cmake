# The symbol ledger abi/ledger.txt -> the linker version script.
#
#   hunting_read_ledger(<ledger> <out_nodes> <out_symbols>)
#       parse the ledger: lines "<node> <symbol>", '#' comments; nodes in the
#       order they first appear (release order), symbols as "<symbol>@<node>".
#   hunting_write_version_script(<ledger> <map>)
#       write the GNU ld version script: one node per ledger node listing its
#       symbols, each node inheriting from the one before, and everything else
#       local.  A function that is not in the ledger is therefore not exported:
#       tests/symbols (check.cmake) names it, and the fix is one ledger line
#       under the newest node.
#   hunting_write_keep_list(<ledger> <file>)
#       the same symbols one per line (objcopy --keep-global-symbols for the
#       static library, cmake/static.cmake).
#
# The ledger is the one list of the public ABI: the shared library's version
# nodes, the static archive's global symbols, the symbols test and the ABI gate
# (tools/abi-check.sh: an added function passes only under a node newer than
# the baseline's) all read it.

function(hunting_read_ledger ledger out_nodes out_symbols)
  file(STRINGS "${ledger}" lines)
  set(nodes "")
  set(symbols "")
  set(seen "")
  set(lineno 0)
  foreach(line IN LISTS lines)
    math(EXPR lineno "${lineno} + 1")
    string(REGEX REPLACE "#.*$" "" line "${line}")
    string(STRIP "${line}" line)
    if(line STREQUAL "")
      continue()
    endif()
    if(NOT line MATCHES "^(HUNTING_[0-9]+\\.[0-9]+)[ \t]+(hunting_[a-z0-9_]+)$")
      message(FATAL_ERROR "${ledger}:${lineno}: expected '<HUNTING_major.minor> <hunting_symbol>', got '${line}'")
    endif()
    set(node "${CMAKE_MATCH_1}")
    set(sym "${CMAKE_MATCH_2}")
    if(sym IN_LIST seen)
      message(FATAL_ERROR "${ledger}:${lineno}: ${sym} is listed twice")
    endif()
    list(APPEND seen "${sym}")
    if(NOT node IN_LIST nodes)
      list(APPEND nodes "${node}")
    endif()
    list(APPEND symbols "${sym}@${node}")
  endforeach()
  if(NOT nodes)
    message(FATAL_ERROR "${ledger}: no symbol listed")
  endif()
  set(${out_nodes} "${nodes}" PARENT_SCOPE)
  set(${out_symbols} "${symbols}" PARENT_SCOPE)
endfunction()

function(hunting_write_version_script ledger map)
  hunting_read_ledger("${ledger}" nodes symbols)
  set(text "/* Written by cmake/ledger.cmake from abi/ledger.txt: do not edit. */\n")
  set(prev "")
  foreach(node IN LISTS nodes)
    string(APPEND text "${node} {\n  global:\n")
    foreach(entry IN LISTS symbols)
      if(entry MATCHES "^(.*)@${node}$")
        string(APPEND text "    ${CMAKE_MATCH_1};\n")
      endif()
    endforeach()
    if(prev STREQUAL "")
      string(APPEND text "  local:\n    *;\n};\n")
    else()
      string(APPEND text "} ${prev};\n")
    endif()
    set(prev "${node}")
  endforeach()
  file(WRITE "${map}.tmp" "${text}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${map}.tmp" "${map}")
  file(REMOVE "${map}.tmp")
endfunction()

function(hunting_write_keep_list ledger out)
  hunting_read_ledger("${ledger}" nodes symbols)
  set(text "")
  foreach(entry IN LISTS symbols)
    string(REGEX REPLACE "@.*$" "" sym "${entry}")
    string(APPEND text "${sym}\n")
  endforeach()
  file(WRITE "${out}.tmp" "${text}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${out}.tmp" "${out}")
  file(REMOVE "${out}.tmp")
endfunction()
