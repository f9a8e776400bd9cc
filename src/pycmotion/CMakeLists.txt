# `import cmotion`: the extension module _cmotion and the package around it,
# built into build/python/cmotion/ (PYTHONPATH=build/python).
set(CMOTION_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/cmotion)

pybind11_add_module(_cmotion MODULE NO_EXTRAS
  module.cc arrays.cc options.cc flags.cc inputs.cc staged_clip.cc frame_stream.cc
  clip_binding.cc analysis_binding.cc silhouettes_binding.cc
  animate_binding.cc animate_request.cc animate_report.cc repair_binding.cc
  # The commands' own helpers: reference input and flag parsing.
  ${PROJECT_SOURCE_DIR}/src/cmotion/exe/cli_util.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/exe/repair_flags.cc
  ${PROJECT_SOURCE_DIR}/src/cmotion/exe/reference_input.cc)
target_include_directories(_cmotion PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(_cmotion PRIVATE cmotion_puppet cmotion_eval cmotion_match cmotion_manifold
  cmotion_render cmotion_pipeline cmotion_segment CLI11::CLI11 nlohmann_json::nlohmann_json
  cmotion_build_flags)
set_target_properties(_cmotion PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMOTION_PYTHON_DIR})

# The package's Python files beside it, copied at every build.
set(cmotion_python_files __init__.py __init__.pyi py.typed)
set(cmotion_python_copies "")
foreach(f ${cmotion_python_files})
  add_custom_command(OUTPUT ${CMOTION_PYTHON_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/package/cmotion/${f}
            ${CMOTION_PYTHON_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package/cmotion/${f})
  list(APPEND cmotion_python_copies ${CMOTION_PYTHON_DIR}/${f})
endforeach()
add_custom_target(cmotion_python_files ALL DEPENDS ${cmotion_python_copies})
# `cmake --build build --target python` (make python): the module alone.
add_custom_target(python DEPENDS _cmotion cmotion_python_files)

# Installed into the interpreter's own package folder under the prefix.
if(NOT DEFINED CMOTION_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sys; print('dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages')"
    OUTPUT_VARIABLE cmotion_packages OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(CMOTION_PYTHON_INSTALL_DIR
      "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${cmotion_packages}"
      CACHE STRING "Where cmake --install puts the cmotion package, under the prefix")
endif()
install(TARGETS _cmotion LIBRARY DESTINATION ${CMOTION_PYTHON_INSTALL_DIR}/cmotion)
foreach(f ${cmotion_python_files})
  install(FILES package/cmotion/${f} DESTINATION ${CMOTION_PYTHON_INSTALL_DIR}/cmotion)
endforeach()
