# Removes from the assembled package (PACKAGE) every file that has no source in the add-on
# folder (ADDON) any more, so a module deleted or moved in the source tree cannot linger in
# build/pathpace and still be imported by the tests. The compiled modules and the manifest stay.
#   cmake -DADDON=<source addon dir> -DPACKAGE=<build/pathpace> -P prune_package.cmake
file(GLOB_RECURSE _assembled RELATIVE ${PACKAGE} ${PACKAGE}/*)
foreach(_file ${_assembled})
  if(_file MATCHES "^_native\\..*\\.so$" OR _file STREQUAL "blender_manifest.toml" OR _file MATCHES "__pycache__")
    continue()
  endif()
  if(NOT EXISTS ${ADDON}/${_file})
    message(STATUS "pathpace package: removing ${_file} (no longer in addon/)")
    file(REMOVE ${PACKAGE}/${_file})
  endif()
endforeach()
