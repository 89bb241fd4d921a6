crossroads_module(mapbuild
  SOURCES mapbuild.cpp
  DEPS crossroads_sites crossroads_net crossroads_sumo crossroads_report crossroads_core GDAL::GDAL pugixml::pugixml)
