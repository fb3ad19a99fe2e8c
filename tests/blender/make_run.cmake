# The run the Blender add-on's tests import: tests/scenes/blender_smoke.json
# run into OUT, and its VDB volumes exported there.
# cmake -DWISP=<wisp> -DSCENE=<scene> -DOUT=<folder> -P make_run.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${WISP} run ${SCENE} --out ${OUT} --quiet COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${WISP} export ${OUT} --format vdb COMMAND_ERROR_IS_FATAL ANY)
