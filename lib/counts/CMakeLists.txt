# libgsf reads the OLE2 container of .xls workbooks (see workbook.hpp for why not freexl).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSF REQUIRED IMPORTED_TARGET libgsf-1)
crossroads_module(counts
  SOURCES counts.cpp fields.cpp grid.cpp workbook.cpp gridsmart.cpp miovision.cpp sources.cpp
  DEPS crossroads_csv crossroads_core crossroads_format PkgConfig::GSF)
