# refsplat as a library others can take (docs/api.md):
#   refsplat_static  librefsplat.a: the module libraries' objects in one archive
#   refsplat_shared  librefsplat.so: the same sources again, position-independent
# (the modules themselves are not PIC: PIC measured 8-15 % slower frames, so
# the programs keep linking the modules), installed with the public headers
# (the closure of the API's headers; no private *_p.h), the tools, the
# plugins, and the CMake and pkg-config packages.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(REFSPLAT_MODULES refsplat_util refsplat_raster refsplat_volume refsplat_scene refsplat_splat refsplat_io)
# The installed headers: what the API's headers include, transitively
# (tests/check_installed_headers.sh keeps this list closed).
set(REFSPLAT_PUBLIC_HEADERS
  io/drawlist_file.h io/image_compare.h io/image_hash.h io/image_io.h io/scene_file.h io/scene_volume.h
  io/volume_file.h
  raster/drawlist.h raster/framebuffer.h raster/renderer.h raster/state.h raster/texture.h
  scene/examples.h scene/names.h scene/scene.h scene/technique_params.h
  splat/frame.h splat/kernels.h
  util/bulk_allocator.h
  volume/camera.h volume/colormap.h volume/derived.h volume/field.h volume/grid.h volume/isosurface.h
  volume/octree.h volume/procedural.h volume/selection.h volume/traversal.h volume/vertical.h)

set(REFSPLAT_LIBRARY_SOURCES)
set(REFSPLAT_LIBRARY_OBJECTS)
foreach(module ${REFSPLAT_MODULES})
  get_target_property(sources ${module} SOURCES)
  list(APPEND REFSPLAT_LIBRARY_SOURCES ${sources})
  list(APPEND REFSPLAT_LIBRARY_OBJECTS $<TARGET_OBJECTS:${module}>)
endforeach()

# Where an installed program or library looks for the plugins (besides
# REFSPLAT_PLUGIN_DIR and the places beside itself: plugin_loader.cpp).
set(REFSPLAT_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/refsplat)
set_source_files_properties(src/io/plugins/plugin_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS REFSPLAT_INSTALL_PLUGIN_DIR="${REFSPLAT_INSTALL_PLUGIN_DIR}")

set(refsplat_private_deps TBB::tbb PkgConfig::PNG ZLIB::ZLIB fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

add_library(refsplat_static STATIC ${REFSPLAT_LIBRARY_OBJECTS})
add_library(refsplat_shared SHARED ${REFSPLAT_LIBRARY_SOURCES})
set_target_properties(refsplat_shared PROPERTIES POSITION_INDEPENDENT_CODE ON VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
foreach(lib refsplat_static refsplat_shared)
  set_target_properties(${lib} PROPERTIES OUTPUT_NAME refsplat ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  target_include_directories(${lib} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/refsplat>)
  target_link_libraries(${lib} PUBLIC glm::glm PRIVATE ${refsplat_private_deps})
endforeach()
# The sanitizer trees test the programs, which link the modules: the
# position-independent copy would only double their build.
if(REFSPLAT_SANITIZE)
  set_target_properties(refsplat_shared PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
set_target_properties(refsplat_shared PROPERTIES EXPORT_NAME refsplat)
set_target_properties(refsplat_static PROPERTIES EXPORT_NAME refsplat_static)
add_library(refsplat::refsplat ALIAS refsplat_shared)
add_library(refsplat::refsplat_static ALIAS refsplat_static)

install(TARGETS refsplat_shared refsplat_static EXPORT refsplatTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS refsplat_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(REFSPLAT_GL)
  install(TARGETS refsplat_gl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(TARGETS refsplat_images_plugin refsplat_netcdf_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/refsplat)
foreach(h ${REFSPLAT_PUBLIC_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES src/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/refsplat/${dir})
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/util/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/refsplat/util)
install(FILES include/refsplat/refsplat.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/refsplat)

install(EXPORT refsplatTargets NAMESPACE refsplat:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/refsplat)
configure_package_config_file(cmake/refsplatConfig.cmake.in ${CMAKE_BINARY_DIR}/refsplatConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/refsplat)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/refsplatConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/refsplatConfig.cmake ${CMAKE_BINARY_DIR}/refsplatConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/refsplat)
file(RELATIVE_PATH REFSPLAT_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/refsplat.pc.in ${CMAKE_BINARY_DIR}/refsplat.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/refsplat.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
