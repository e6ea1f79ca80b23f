# The paper's bed scene, shared by the plugins that build or read a bedload
# bed: the layer rule and the loose packings (packing.hpp), and the port type
# bed_scene (bed_scene.hpp). A static library linked into each such plugin
# (not a plugin itself, and not part of the framework).
add_library(bedload_beds STATIC packing.cpp campaign_table.cpp)
add_library(bedload::beds ALIAS bedload_beds)
set_target_properties(bedload_beds PROPERTIES EXPORT_NAME beds POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(bedload_beds PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bedload_beds PUBLIC bedload::framework)
bedload_set_warnings(bedload_beds)
install(TARGETS bedload_beds EXPORT bedloadTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/bedload DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
