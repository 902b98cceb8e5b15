# One executable per examples/<NN_name>/main.cpp, named after the folder without its
# number (examples/01_single_beam -> single_beam), plus the main job diametral_compression.
file(GLOB beamdem_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
foreach(src ${beamdem_examples})
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  string(REGEX REPLACE "^[0-9]+_" "" name ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE beamdem_dev)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
