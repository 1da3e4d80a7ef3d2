# The documented install command, tested as a user runs it: the package installed into a prefix
# and into a virtual environment (no network: the venv has no pip and sees Debian's numpy), then
# imported from there, not from the build tree.
#   cmake -DBUILD_DIR=… -DPYTHON=… -DWORK_DIR=… -DSITE=lib/python3.X/site-packages -P check_install.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run)
  # From WORK_DIR: python -c puts the current directory first on sys.path.
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

# (Lines, not semicolons: a semicolon would split the CMake argument.)
set(check "import quatframe, quatframe.scipy
r = quatframe.FrameRotation.from_axis_angle([0, 0, 1], 1.0, to='B', from_='A')
assert abs(quatframe.scipy.Rotation.from_quat([0, 0, 0.6, 0.8]).as_matrix()[0, 1] + 0.96) < 1e-15
print(quatframe.__file__)")

# 1. A prefix, reached through PYTHONPATH.
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --component python --prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${WORK_DIR}/prefix/${SITE} ${PYTHON} -c "${check}")
if(NOT last_output MATCHES "^${WORK_DIR}/prefix/")
  message(FATAL_ERROR "quatframe was imported from ${last_output}, not from the prefix")
endif()

# 2. A virtual environment: its own site-packages, no PYTHONPATH.
run(${PYTHON} -m venv --without-pip --system-site-packages ${WORK_DIR}/venv)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --component python --prefix ${WORK_DIR}/venv)
run(${CMAKE_COMMAND} -E env --unset=PYTHONPATH ${WORK_DIR}/venv/bin/python -c "${check}")
if(NOT last_output MATCHES "^${WORK_DIR}/venv/")
  message(FATAL_ERROR "quatframe was imported from ${last_output}, not from the virtual environment")
endif()
message(STATUS "installed and imported from ${WORK_DIR}/prefix and ${WORK_DIR}/venv")
