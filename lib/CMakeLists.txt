# Modules in dependency order: later ones may use earlier ones, never the other way round.
# Leaves: core, csv (every CSV read), format (the CSV, SVG and HTML writers), sumo. Each module's DEPS name
# every module whose headers it includes (movements before sites: a site resolves to a
# movements::SiteJunction).
set(CROSSROADS_MODULES core csv format sumo net geom counts movements sites mapbuild demand signals geh crop calib mix policy eval learn qnet reconstruct experiments)
foreach(module IN LISTS CROSSROADS_MODULES)
  add_subdirectory(${module})
endforeach()
