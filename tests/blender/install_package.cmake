# scripts/package-blender-addon.sh's zip installs into a fresh Blender user
# folder and enables, and its operator is then registered.
# cmake -DSOURCE_DIR=<tree> -DBLENDER=<blender> -DWORK=<folder> -P install_package.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/scripts)
execute_process(COMMAND bash ${SOURCE_DIR}/scripts/package-blender-addon.sh ${WORK}/wisp_import.zip
  COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${CMAKE_COMMAND} -E env BLENDER_USER_SCRIPTS=${WORK}/scripts
  ${BLENDER} -b --factory-startup --python-exit-code 1
  --python ${SOURCE_DIR}/tests/blender/test_package.py -- ${WORK}/wisp_import.zip ${WORK}/scripts
  COMMAND_ERROR_IS_FATAL ANY)
