# Modules in dependency order: later ones may use earlier ones, never the other way round.
# Leaves: core, csv (every CSV read), format (the CSV, SVG and HTML writers), sumo. Each module's DEPS name
# every module whose headers it includes (sites before movements: the movements of a site are
# mapped at the sites::SiteJunction it resolves to).
set(CROSSROADS_MODULES core csv format sumo net geom counts sites movements mapbuild demand signals geh crop calib mix policy eval learn qnet reconstruct experiments)
foreach(module IN LISTS CROSSROADS_MODULES)
  add_subdirectory(${module})
endforeach()
