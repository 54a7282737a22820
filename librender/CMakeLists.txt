# librender (icerender_lib): off-screen OpenGL 3.3 core through OSMesa
# (llvmpipe), PNG output, overlays, sequences. Links libOSMesa's exported GL
# entry points directly (GL_GLEXT_PROTOTYPES), so no loader is needed. Text
# through FreeType in DejaVu Sans (fonts-dejavu-core, read at run time).
file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(srcs)
  add_library(icerender_lib STATIC ${srcs})
  target_include_directories(icerender_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(icerender_lib PUBLIC ice PkgConfig::OSMESA PNG::PNG
                                      PRIVATE nlohmann_json::nlohmann_json Freetype::Freetype)
else()  # not written yet
  add_library(icerender_lib INTERFACE)
endif()
