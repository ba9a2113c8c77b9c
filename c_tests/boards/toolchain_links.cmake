# The toolchain's own link settings, for the test board (board.cmake) to compose with: which
# C library its specs files choose, whether it links without one, and its link scripts, from
# the flags CMake puts on a C program's link line. tests/cross/toolchain_links.cmake checks
# the reading of the flags (cmake -P).

# _sunsafepoint_link_words(FLAGS KEPT SPECS SCRIPTS NO_LIBS): the compiler driver's flags
# FLAGS (a command line) as words, in KEPT those that are not a link script, and the specs
# files (--specs=FILE, -specs FILE), link scripts (-T FILE, -TFILE, and -T or --script given
# the linker with -Wl, or -Xlinker) and options without the C library (-nostdlib,
# -nodefaultlibs, -nolibc) found.
function(_sunsafepoint_link_words flags kept_out specs_out scripts_out no_libs_out)
  separate_arguments(words UNIX_COMMAND "${flags}")
  set(kept "")
  set(specs "")
  set(scripts "")
  set(no_libs "")
  set(pending "")          # what the previous word makes of this one: specs, script, linker
  set(linker_script OFF)   # the previous argument to the linker was -T or --script
  foreach(word IN LISTS words)
    set(linker "")         # this word is arguments to the linker: -Wl, or -Xlinker
    if(pending STREQUAL "specs")
      list(APPEND specs "${word}")
      list(APPEND kept "${word}")
    elseif(pending STREQUAL "script")
      list(APPEND scripts "${word}")
    elseif(pending STREQUAL "linker")
      set(linker Xlinker)
      set(arguments "${word}")
    elseif(word MATCHES "^--?specs$")
      set(pending specs)
      list(APPEND kept "${word}")
      continue()
    elseif(word STREQUAL "-T")
      set(pending script)
      continue()
    elseif(word STREQUAL "-Xlinker")
      set(pending linker)
      continue()
    elseif(word MATCHES "^-Wl,(.*)$")
      set(linker Wl)
      string(REPLACE "," ";" arguments "${CMAKE_MATCH_1}")
    else()
      if(word MATCHES "^--?specs=(.+)$")
        list(APPEND specs "${CMAKE_MATCH_1}")
      elseif(word MATCHES "^-(nostdlib|nodefaultlibs|nolibc)$")
        list(APPEND no_libs "${word}")
      endif()
      # -TFILE, but -Ttext=ADDRESS and its kin are a section's address, not a script.
      if(word MATCHES "^-T(.+)$" AND NOT word MATCHES "^-T(text|data|bss|[a-z]+-segment)(=|$)")
        string(SUBSTRING "${word}" 2 -1 file)
        list(APPEND scripts "${file}")
      else()
        list(APPEND kept "${word}")
      endif()
    endif()
    set(pending "")
    if(linker)
      set(linker_kept "")
      foreach(argument IN LISTS arguments)
        if(linker_script)
          list(APPEND scripts "${argument}")
          set(linker_script OFF)
        elseif(argument MATCHES "^(-T|--?script)$")
          set(linker_script ON)
        elseif(argument MATCHES "^(-T|--?script=)(.+)$"
               AND NOT argument MATCHES "^-T(text|data|bss|[a-z]+-segment)(=|$)")
          string(REGEX REPLACE "^(-T|--?script=)" "" file "${argument}")
          list(APPEND scripts "${file}")
        else()
          list(APPEND linker_kept "${argument}")
        endif()
      endforeach()
      if(linker_kept AND linker STREQUAL "Xlinker")
        list(APPEND kept -Xlinker "${linker_kept}")
      elseif(linker_kept)
        list(JOIN linker_kept "," joined)
        list(APPEND kept "-Wl,${joined}")
      endif()
    endif()
  endforeach()
  set(${kept_out} "${kept}" PARENT_SCOPE)
  set(${specs_out} "${specs}" PARENT_SCOPE)
  set(${scripts_out} "${scripts}" PARENT_SCOPE)
  set(${no_libs_out} "${no_libs}" PARENT_SCOPE)
endfunction()

# _sunsafepoint_toolchain_links(PREFIX): the toolchain's own link settings, from every
# variable CMake puts on the link line of a C program: CMAKE_C_FLAGS, CMAKE_EXE_LINKER_FLAGS,
# CMAKE_C_LINK_FLAGS, and the CMAKE_C_FLAGS_<CONFIG> and CMAKE_EXE_LINKER_FLAGS_<CONFIG> of
# the build type (of each configuration, under a multi-configuration generator). A toolchain
# file's *_INIT values are in these by now: enable_language folds them in (with CFLAGS and
# LDFLAGS from the environment), unless the variable came with -D, and then no link line has
# them; so the variables are read as they are here. Sets
#   PREFIX_SPECS     the toolchain's specs files, as "--specs=FILE (VARIABLE)"
#   PREFIX_NOSYS     those of them that are nosys.specs, the same way
#   PREFIX_NO_LIBS   -nostdlib, -nodefaultlibs or -nolibc found, as "FLAG (VARIABLE)"
#   PREFIX_SCRIPTS   the link scripts found, as "-T FILE (VARIABLE)"; each variable that
#                    has one is set without it in the caller's scope (c_tests/ and below:
#                    the test programs)
#   PREFIX_RDIMON    ALL if every link has rdimon.specs (newlib with semihosting) already,
#                    else the configurations whose own flags have it
function(_sunsafepoint_toolchain_links prefix)
  get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
  if(multi_config)
    set(configs ${CMAKE_CONFIGURATION_TYPES})
  else()
    set(configs ${CMAKE_BUILD_TYPE})
  endif()
  set(specs "")
  set(nosys "")
  set(no_libs "")
  set(scripts "")
  set(rdimon "")
  foreach(config IN ITEMS "<all>" ${configs})
    if(config STREQUAL "<all>")
      set(variables CMAKE_C_FLAGS CMAKE_EXE_LINKER_FLAGS CMAKE_C_LINK_FLAGS)
    else()
      string(TOUPPER "${config}" upper)
      set(variables CMAKE_C_FLAGS_${upper} CMAKE_EXE_LINKER_FLAGS_${upper})
    endif()
    foreach(variable IN LISTS variables)
      _sunsafepoint_link_words("${${variable}}" kept found_specs found_scripts found_no_libs)
      foreach(file IN LISTS found_specs)
        list(APPEND specs "--specs=${file} (${variable})")
        get_filename_component(name "${file}" NAME)
        # rdimon.specs and its variants (rdimon-v2m.specs) rename the same spec: one only.
        if(name MATCHES "^rdimon.*\\.specs$" AND NOT "ALL" IN_LIST rdimon)
          if(config STREQUAL "<all>")
            set(rdimon ALL)
          else()
            list(APPEND rdimon "${config}")
          endif()
        elseif(name STREQUAL "nosys.specs")
          list(APPEND nosys "--specs=${file} (${variable})")
        endif()
      endforeach()
      foreach(flag IN LISTS found_no_libs)
        list(APPEND no_libs "${flag} (${variable})")
      endforeach()
      if(found_scripts)
        foreach(file IN LISTS found_scripts)
          list(APPEND scripts "-T ${file} (${variable})")
        endforeach()
        # Back to a command line; a word with blanks or quotes quoted again.
        set(line "")
        foreach(word IN LISTS kept)
          if(word MATCHES "[ \t\"'\\\\]")
            string(REPLACE "\\" "\\\\" word "${word}")
            string(REPLACE "\"" "\\\"" word "${word}")
            set(word "\"${word}\"")
          endif()
          list(APPEND line "${word}")
        endforeach()
        list(JOIN line " " line)
        set(${variable} "${line}" PARENT_SCOPE)
      endif()
    endforeach()
  endforeach()
  foreach(result SPECS NOSYS NO_LIBS SCRIPTS RDIMON)
    string(TOLOWER "${result}" name)
    set(${prefix}_${result} "${${name}}" PARENT_SCOPE)
  endforeach()
endfunction()
