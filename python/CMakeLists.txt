# The Python package quatframe: the extension module quatframe._core (pybind11) and the pure
# Python files beside it, assembled in ${CMAKE_BINARY_DIR}/python so that
#   PYTHONPATH=build/python python3 -c "import quatframe"
# works after the build. `cmake --install build --component python --prefix P` puts the package in
# P/${QUATFRAME_PYTHON_INSTALL_DIR} (a virtual environment's site-packages when P is the venv).
set(QUATFRAME_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/quatframe)

pybind11_add_module(quatframe_python MODULE
  src/module.cpp src/scipy_rotation.cpp src/native.cpp)
target_link_libraries(quatframe_python PRIVATE quatframe quatframe::batch quatframe::frames_file)
target_compile_options(quatframe_python PRIVATE ${QUATFRAME_WARNINGS} -Wno-shadow -Wno-conversion)
set_target_properties(quatframe_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${QUATFRAME_PYTHON_PACKAGE_DIR}
  CXX_VISIBILITY_PRESET hidden)

# The pure Python part (modules, stubs, the PEP 561 marker), copied at configure time: an edit
# re-runs the configure step.
set(QUATFRAME_PYTHON_FILES __init__.py scipy.py scipy.pyi _core.pyi py.typed)
foreach(f IN LISTS QUATFRAME_PYTHON_FILES)
  configure_file(quatframe/${f} ${QUATFRAME_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

set(QUATFRAME_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install --component python` puts the package, relative to the prefix")
install(TARGETS quatframe_python LIBRARY DESTINATION ${QUATFRAME_PYTHON_INSTALL_DIR}/quatframe COMPONENT python)
list(TRANSFORM QUATFRAME_PYTHON_FILES PREPEND ${QUATFRAME_PYTHON_PACKAGE_DIR}/)
install(FILES ${QUATFRAME_PYTHON_FILES} DESTINATION ${QUATFRAME_PYTHON_INSTALL_DIR}/quatframe COMPONENT python)

if(QUATFRAME_BUILD_TESTS)
  # The Python tests (python/tests, pytest), scipy's own tests of Rotation, Slerp and
  # RotationSpline run against quatframe.scipy, the stubs checked by mypy on the example
  # scripts, and the install command. pytest and mypy missing is a failure, not a skip:
  # scripts/setup --test-tools installs them.
  set(_qf_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MYPYPATH=${CMAKE_BINARY_DIR}/python")
  add_test(NAME python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME python.scipy_suite
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -p scipy_dropin
            --pyargs scipy.spatial.transform.tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME python.examples
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/seed_example.py)
  add_test(NAME python.mypy
    COMMAND ${Python_EXECUTABLE} -m mypy --strict --no-incremental --cache-dir=/dev/null
            ${PROJECT_SOURCE_DIR}/examples/python/seed_example.py ${PROJECT_SOURCE_DIR}/examples/python/scipy_switch.py)
  add_test(NAME python.install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPYTHON=${Python_EXECUTABLE}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check -DSITE=${QUATFRAME_PYTHON_INSTALL_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_install.cmake)
  set_tests_properties(python.pytest python.scipy_suite python.examples python.mypy python.install PROPERTIES
    ENVIRONMENT "${_qf_env}" LABELS python TIMEOUT 600)
  set_property(TEST python.scipy_suite APPEND PROPERTY ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/tests")
endif()
