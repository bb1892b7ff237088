# The Python module autotelic: the C extension autotelic._core (bindings.cpp, python_signal.cpp) beside the
# package's Python files, both laid out in ${CMAKE_BINARY_DIR}/python/autotelic so that that folder on
# sys.path (scripts/python puts it in .venv) imports the package as built.
set(autotelic_python_dir ${CMAKE_BINARY_DIR}/python/autotelic)

pybind11_add_module(autotelic_python agent_run.cpp bindings.cpp env_core.cpp python_signal.cpp)
set_target_properties(autotelic_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${autotelic_python_dir})
target_link_libraries(autotelic_python PRIVATE autotelic::io)
# pybind11 links with a bare -flto, which makes g++'s lto-wrapper warn that it runs its LTRANS jobs one by one;
# -flto=auto (the last -flto wins) runs them in parallel and prints nothing.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(autotelic_python PRIVATE -flto=auto)
endif()

set(autotelic_python_files __init__.py env.py vector_env.py recorder.py spaces.py render.py _core.pyi py.typed)
set(autotelic_python_copies)
foreach(f ${autotelic_python_files})
  add_custom_command(OUTPUT ${autotelic_python_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/autotelic/${f} ${autotelic_python_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/autotelic/${f})
  list(APPEND autotelic_python_copies ${autotelic_python_dir}/${f})
endforeach()
add_custom_target(autotelic_python_files ALL DEPENDS ${autotelic_python_copies})
add_dependencies(autotelic_python autotelic_python_files)
