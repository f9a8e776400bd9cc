# The Python module (`import cmotion`, src/pycmotion/): built with
# -DCMOTION_BUILD_PYTHON=ON (`make python`) when pybind11 and an interpreter with
# numpy are found; never with the sanitizers (an ASan-built extension needs libasan preloaded into python).
# Off by default for now (`make python` turns it on): the module needs the
# libraries compiled position-independent, and it has not yet been run against
# the stages redesign in the default build's tests.
option(CMOTION_BUILD_PYTHON "Build the Python module into build/python when pybind11 is found"
       OFF)
if(CMOTION_ENABLE_ASAN OR CMOTION_ENABLE_UBSAN)
  set(CMOTION_BUILD_PYTHON OFF)
endif()
set(CMOTION_PYTHON OFF)

# The interpreter whose numpy the module is used with: the first python3 on
# PATH that imports numpy, else Debian's /usr/bin/python3 (a pyenv or venv
# python3 first on PATH may have no numpy). -DPython_EXECUTABLE=... chooses.
function(cmotion_find_python_with_numpy)
  if(DEFINED Python_EXECUTABLE)
    return()
  endif()
  find_program(cmotion_path_python3 NAMES python3 NO_CACHE)
  foreach(candidate ${cmotion_path_python3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE failed
                      OUTPUT_QUIET ERROR_QUIET)
      if(NOT failed)
        set(Python_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python the module is built for")
        return()
      endif()
    endif()
  endforeach()
endfunction()

if(CMOTION_BUILD_PYTHON)
  cmotion_find_python_with_numpy()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(CMOTION_PYTHON ON)
    message(STATUS "cmotion: the Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "cmotion: no Python module (needs pybind11-dev, python3-dev and python3-numpy)")
  endif()
endif()
