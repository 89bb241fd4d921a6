crossroads_module(core
  SOURCES errors.cpp file_kind.cpp interrupt.cpp output.cpp process.cpp progress.cpp quote.cpp ranges.cpp text.cpp xml.cpp
  DEPS OpenSSL::Crypto Threads::Threads)
