# bifurc::python — the Python package `bifurc` (docs/python.md): the extension `bifurc._bifurc`
# (pybind11 over the runner library, tools/runner/runner.h, and the detect, suite, sweep and phantom
# calls beside it) and the pure-Python package around it (bifurc/*.py: the public API, the
# errors, the PyTorch data set), assembled in build/python/bifurc/ so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import bifurc"` works. Debian's pybind11-dev and
# python3-dev (tools/setup.sh); nothing is downloaded.
#
# It may use every library of the project; nothing links it.

# Debian's interpreter, not one that a PATH (pyenv, a venv) puts first: the module is built for
# one Python ABI, and /usr/bin/python3 is the one with python3-numpy and python3-torch.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bifurc module is built for")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

# NO_EXTRAS: no link-time optimisation (minutes of linking for nothing the bindings need).
pybind11_add_module(bifurc_python MODULE NO_EXTRAS
  module.cc
  convert.cc
  job.cc
  run_bindings.cc
  detect_bindings.cc
  phantom_bindings.cc
  batch_bindings.cc
  stream_bindings.cc
  outside_bindings.cc)
set_target_properties(bifurc_python PROPERTIES
  OUTPUT_NAME _bifurc
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/bifurc)
target_include_directories(bifurc_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_python PRIVATE bifurc::runner bifurc::studies bifurc::report bifurc::scenario bifurc::pipeline bifurc::phantoms
  bifurc::sim bifurc::formats nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
# The project's static libraries inside the module keep their symbols to themselves: a smaller
# dynamic symbol table (faster import) and no clash with another extension's copies.
target_link_options(bifurc_python PRIVATE -Wl,--exclude-libs,ALL)

# The pure-Python files, copied beside the extension (again whenever one changes), and
# byte-compiled there, so that an interpreter that does not write __pycache__
# (PYTHONDONTWRITEBYTECODE) does not compile the package at every import (~14 ms). They are
# sources of the module's target: one target builds the whole package.
set(_bifurc_py_files __init__.py _errors.py data.py torchdata.py __init__.pyi py.typed)
set(_bifurc_py_outputs "")
foreach(f ${_bifurc_py_files})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/bifurc/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/bifurc/${f}
            ${CMAKE_BINARY_DIR}/python/bifurc/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bifurc/${f}
    COMMENT "Python package: bifurc/${f}")
  list(APPEND _bifurc_py_outputs ${CMAKE_BINARY_DIR}/python/bifurc/${f})
endforeach()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bifurc_pyc.stamp
  COMMAND ${Python3_EXECUTABLE} -m compileall -q ${CMAKE_BINARY_DIR}/python/bifurc
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/bifurc_pyc.stamp
  DEPENDS ${_bifurc_py_outputs}
  COMMENT "Python package: byte-compiling")
target_sources(bifurc_python PRIVATE ${_bifurc_py_outputs} ${CMAKE_CURRENT_BINARY_DIR}/bifurc_pyc.stamp)
