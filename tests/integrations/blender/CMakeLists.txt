# Each test_*.py runs in headless Blender with the add-on installed from the build's zip
# into a user folder of its own (BLENDER_USER_CONFIG/SCRIPTS under the build tree), so
# nothing reaches the machine's Blender setup. Without Blender the tests fail loudly:
# `bash scripts/setup.sh --tests` installs it.
find_program(MVCS_BLENDER blender)
file(GLOB MVCS_BLENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(script ${MVCS_BLENDER_TESTS})
  get_filename_component(name ${script} NAME_WE)
  set(test blender_${name})
  if(MVCS_BLENDER)
    set(home ${CMAKE_BINARY_DIR}/blender-tests/${name})
    # Blender writes its crash report to $TMPDIR/blender.crash.txt: a folder per test keeps
    # parallel tests' reports apart, and a failing run prints its report (where Blender
    # crashed).
    set(tmp ${CMAKE_BINARY_DIR}/blender-tests/${name}.tmp)
    file(MAKE_DIRECTORY ${tmp})
    add_test(NAME ${test}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_blender.sh
              ${MVCS_BLENDER} -b --factory-startup --python-exit-code 1 --python ${script}
              -- --mvcs $<TARGET_FILE:mvcs> --shared ${CMAKE_SOURCE_DIR}/../shared
                 --addon ${MVCS_BLENDER_ZIP} --work ${home})
    set_tests_properties(${test} PROPERTIES LABELS blender TIMEOUT 300
      ENVIRONMENT "TMPDIR=${tmp};BLENDER_USER_CONFIG=${home}/config;BLENDER_USER_SCRIPTS=${home}/scripts;BLENDER_USER_DATAFILES=${home}/datafiles")
  else()
    add_test(NAME ${test} COMMAND sh -c
      "echo 'Blender is not installed: run bash scripts/setup.sh --tests, then cmake again' >&2; exit 1")
    set_tests_properties(${test} PROPERTIES LABELS blender)
  endif()
endforeach()

# Recording in Blender's UI needs a window: Blender under Xvfb (package xvfb), keys sent
# through its event system (--enable-event-simulate).
find_program(MVCS_XVFB_RUN xvfb-run)
set(home ${CMAKE_BINARY_DIR}/blender-tests/ui_recording)
if(MVCS_BLENDER AND MVCS_XVFB_RUN)
  add_test(NAME blender_ui_recording
    COMMAND ${MVCS_XVFB_RUN} -a -s "-screen 0 1280x800x24"
            ${MVCS_BLENDER} --factory-startup --enable-event-simulate
            --python ${CMAKE_CURRENT_SOURCE_DIR}/ui_recording.py
            -- --mvcs $<TARGET_FILE:mvcs> --shared ${CMAKE_SOURCE_DIR}/../shared
               --addon ${MVCS_BLENDER_ZIP} --work ${home})
  set_tests_properties(blender_ui_recording PROPERTIES LABELS blender TIMEOUT 180
    ENVIRONMENT "BLENDER_USER_CONFIG=${home}/config;BLENDER_USER_SCRIPTS=${home}/scripts;BLENDER_USER_DATAFILES=${home}/datafiles")
else()
  add_test(NAME blender_ui_recording COMMAND sh -c
    "echo 'Blender or xvfb-run is not installed: run bash scripts/setup.sh --tests, then cmake again' >&2; exit 1")
  set_tests_properties(blender_ui_recording PROPERTIES LABELS blender)
endif()
