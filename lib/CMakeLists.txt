# Modules in dependency order: later ones may use earlier ones, never the other way round.
# Leaves: core, report, sumo (sumo uses report only for XML escaping). A module folder without a CMakeLists.txt yet is skipped.
set(CROSSROADS_MODULES core report sumo net counts sites movements mapbuild demand signals calib mix policy eval reconstruct experiments)
foreach(module IN LISTS CROSSROADS_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
