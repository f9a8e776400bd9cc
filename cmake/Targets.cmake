# Per-target settings: warnings and sanitizers are attached to cmotion's own
# targets only, never set as global flags.
add_library(cmotion_build_flags INTERFACE)
target_compile_features(cmotion_build_flags INTERFACE cxx_std_20)
target_compile_options(cmotion_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough
  # cmotion never reads errno after a math call nor traps on floating-point
  # exceptions: without them std::sqrt is one instruction, and loops with
  # floating-point comparisons and selects vectorize. Neither changes a
  # computed value (both are IEEE-exact; no reassociation is allowed).
  -fno-math-errno -fno-trapping-math
  # GCC 12 reports false positives inside libstdc++ string concatenation
  # (PR 105329) and nlohmann::json iterators; neither is in cmotion's code.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-maybe-uninitialized>)

set(cmotion_sanitizers "")
if(CMOTION_ENABLE_ASAN)
  list(APPEND cmotion_sanitizers address)
endif()
if(CMOTION_ENABLE_UBSAN)
  list(APPEND cmotion_sanitizers undefined)
endif()
if(cmotion_sanitizers)
  list(JOIN cmotion_sanitizers "," cmotion_sanitizer_list)
  target_compile_options(cmotion_build_flags INTERFACE
    -fsanitize=${cmotion_sanitizer_list} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(cmotion_build_flags INTERFACE -fsanitize=${cmotion_sanitizer_list})
endif()

# cmotion_add_library(NAME SOURCES ... DEPS ...): one library per module.
function(cmotion_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE cmotion_build_flags)
  if(CMOTION_PYTHON)
    # Linked into the Python module (a shared object) too. Without semantic
    # interposition GCC inlines across functions as it does without -fPIC.
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()
