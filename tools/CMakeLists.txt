# One thin main per command; each links the one library that holds its entry point.
set(tool_libs
  "reconstruct=crossroads_reconstruct"
  "geh-report=crossroads_geh"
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

# train needs libtorch (lib/qnet); without it the other commands build as before. eval does not
# link it (loading libtorch costs about a second per process): --policy torch:FILE.pt loads the
# plugin crossroads-torch-policy.so beside it (lib/qnet/torch_plugin.cpp), built with it.
if(TARGET crossroads_qnet)
  crossroads_tool(train LIBS crossroads_qnet)
  if(TARGET eval)
    add_dependencies(eval crossroads_torch_policy)
  endif()
endif()
