# ctest example_cli_convention: one command-line convention across the examples. Runs
# every example's --help (EXES: name=path pairs) and reads the options it lists, then
# fails when
#   - two examples spell one quantity differently: a table of known synonyms below (the
#     first spelling of each group is the convention), and any two names that differ
#     only in '-' against '_' (--sigma-f, --sigma_f);
#   - a spelling the examples gave up (cli.hpp, `renamed`) is still listed;
#   - an example does not list --json FILE;
#   - the default of --dim differs: 2 wherever one dimension is the default (the
#     cantilever's "both", which runs each dimension, is another choice, not another
#     default of the same one).
# The convention (docs/howto.md, "Options"): words for quantities named in words
# (--radius, --height, --tolerance, --particles, --min-bonds), the model's symbols for
# its parameters (--E_M, --nu_M, --E_mu, --r_mu, --sigma_f, --sigma_t, --tau_f, --Z).
cmake_minimum_required(VERSION 3.20)

# synonym groups: the convention first, then spellings of the same quantity to refuse
set(groups "radius|R|r" "height|h|H" "tolerance|tol" "sigma_f|sigma-f" "sigma_t|sigma-t" "tau_f|tau-f"
           "particles|n|N|count" "diameter|d" "weibull-m|weibull_m|m" "seed|s" "json|summary")

set(failures "")
set(all_names "")
foreach(pair ${EXES})
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 exe)
  execute_process(COMMAND ${exe} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 30)
  if(NOT rc EQUAL 0)
    string(APPEND failures "\n  ${name} --help: status ${rc}")
    continue()
  endif()
  # options listed one a line, and those in the usage line's brackets ("[--json FILE]":
  # put on a line of their own first, since a '[' in a CMake list element hides the ';')
  string(REPLACE "[--" "\n  --" listed "${out}")
  string(REGEX MATCHALL "(^|\n) +--[A-Za-z0-9_-]+" lines "${listed}")
  set(opts "")
  foreach(l ${lines})
    string(REGEX REPLACE ".*--" "" o "${l}")
    list(APPEND opts "${o}")
  endforeach()
  list(REMOVE_DUPLICATES opts)
  set(opts_${name} "${opts}")
  list(APPEND all_names ${name})
  if(NOT "json" IN_LIST opts)
    string(APPEND failures "\n  ${name}: --help lists no --json FILE")
  endif()
  # the default of --dim
  if(out MATCHES "\n +--dim [^\n]*\\(default ([0-9a-z]+)")
    set(d "${CMAKE_MATCH_1}")
    if(NOT d STREQUAL "2" AND NOT d STREQUAL "both")
      string(APPEND failures "\n  ${name}: --dim defaults to ${d}; the examples default to 2")
    endif()
    message(STATUS "${name}: --dim default ${d}")
  elseif("dim" IN_LIST opts)
    string(APPEND failures "\n  ${name}: --help does not state the default of --dim")
  endif()
endforeach()

# synonyms: every non-first spelling of a group is refused wherever it is listed
foreach(g ${groups})
  string(REPLACE "|" ";" g "${g}")
  list(GET g 0 canonical)
  list(REMOVE_AT g 0)
  foreach(name ${all_names})
    foreach(alt ${g})
      if(alt IN_LIST opts_${name})
        string(APPEND failures "\n  ${name}: --${alt}; the examples spell this quantity --${canonical}")
      endif()
    endforeach()
  endforeach()
endforeach()

# names that differ only in '-' against '_', across all examples
set(seen "")
foreach(name ${all_names})
  foreach(o ${opts_${name}})
    string(REGEX REPLACE "[-_]" "" key "${o}")
    if(DEFINED spelt_${key} AND NOT spelt_${key} STREQUAL o)
      string(APPEND failures "\n  ${name}: --${o}, but ${by_${key}} spells it --${spelt_${key}}")
    elseif(NOT DEFINED spelt_${key})
      set(spelt_${key} "${o}")
      set(by_${key} "${name}")
    endif()
  endforeach()
endforeach()

# the spellings given up (common/cli.hpp, renamed) must be listed nowhere
file(READ ${CLI_HEADER} cli)
string(REGEX MATCH "renamed\\[\\] = {[^;]*};" table "${cli}")
string(REGEX MATCHALL "{\"[^\"]+\", \"[^\"]+\"}" entries "${table}")
if(NOT entries)
  string(APPEND failures "\n  ${CLI_HEADER}: no renamed[] table found")
endif()
foreach(e ${entries})
  string(REGEX MATCH "{\"([^\"]+)\", \"([^\"]+)\"}" m "${e}")
  foreach(name ${all_names})
    if("${CMAKE_MATCH_1}" IN_LIST opts_${name})
      string(APPEND failures "\n  ${name}: lists --${CMAKE_MATCH_1}, spelt --${CMAKE_MATCH_2} since the one convention")
    endif()
  endforeach()
endforeach()

list(LENGTH all_names n)
if(failures)
  message(FATAL_ERROR "the examples' options break the convention:${failures}")
endif()
message(STATUS "${n} examples, one spelling per quantity")
