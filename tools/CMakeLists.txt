# One thin main per command; each links the one library that holds its entry point.
set(tool_libs
  "reconstruct=crossroads_reconstruct"
  "geh-report=crossroads_calib"
  "mix=crossroads_mix"
  "eval=crossroads_eval"
  "paper=crossroads_experiments")
foreach(entry IN LISTS tool_libs)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 tool)
  list(GET pair 1 lib)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp AND TARGET ${lib})
    crossroads_tool(${tool} LIBS ${lib})
  endif()
endforeach()
