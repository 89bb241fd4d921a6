crossroads_module(mapbuild
  SOURCES mapbuild.cpp
  DEPS crossroads_geom crossroads_net crossroads_sumo crossroads_format crossroads_core GDAL::GDAL pugixml::pugixml)
