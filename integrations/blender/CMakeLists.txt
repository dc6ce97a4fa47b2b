# The Blender add-on, as the zip Blender installs (Edit > Preferences > Add-ons > Install):
# build/mvcs_blender.zip with the package folder mvcs_blender/ at its root.
file(GLOB MVCS_BLENDER_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/mvcs_blender/*.py)
list(TRANSFORM MVCS_BLENDER_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE MVCS_BLENDER_SOURCES)
set(MVCS_BLENDER_ZIP ${CMAKE_BINARY_DIR}/mvcs_blender.zip CACHE INTERNAL "")
add_custom_command(OUTPUT ${MVCS_BLENDER_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${MVCS_BLENDER_ZIP}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${MVCS_BLENDER_ZIP} --format=zip ${MVCS_BLENDER_FILES}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${MVCS_BLENDER_SOURCES}
  COMMENT "Zipping the Blender add-on into mvcs_blender.zip"
  VERBATIM)
add_custom_target(mvcs_blender_addon ALL DEPENDS ${MVCS_BLENDER_ZIP})
