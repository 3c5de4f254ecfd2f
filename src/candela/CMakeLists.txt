# The candela library: every app, test and benchmark links this one target.
# Each module lists its own sources in sources.cmake (explicit lists, no globbing).
set(CANDELA_SOURCES)
foreach(module core image scene geometry camera media materials lights film lpe render photon
               radiosity integrators gl job)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/sources.cmake)
endforeach()

add_library(candela STATIC ${CANDELA_SOURCES})
# Position-independent code, so that the Python module (python/, a shared object) links this
# same library. -fno-semantic-interposition keeps what -fPIC would take away: calls within the
# library stay direct and inlinable, as in an executable (GCC manual, "Options for Code
# Generation Conventions"; Clang accepts it too).
set_target_properties(candela PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(candela PRIVATE -fno-semantic-interposition)
if(CANDELA_FUZZ)
  # libFuzzer's coverage instrumentation for fuzz/, only in the files that read input
  # (fuzz/coverage_allowlist.txt says which and why).
  # The list's hash is on the command line, so that editing it reconfigures and recompiles (the
  # compiler reads the file, which neither ninja nor ccache would otherwise know).
  set(allowlist ${PROJECT_SOURCE_DIR}/fuzz/coverage_allowlist.txt)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${allowlist})
  file(MD5 ${allowlist} allowlist_md5)
  target_compile_options(candela PRIVATE -fsanitize=fuzzer-no-link
    -fsanitize-coverage-allowlist=${allowlist} -DCANDELA_COVERAGE_ALLOWLIST=${allowlist_md5})
endif()
if(CANDELA_SANITIZE)
  # oneTBB's concurrent_hash_map, instantiated by OpenVDB's headers here, downcasts its sentinel
  # pointer 0x3 (rehash_req, oneapi/tbb/concurrent_hash_map.h): third-party header code that
  # clang's UBSan alignment check stops at. Only this check, only in this file.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/scene/vdb_file.cpp PROPERTIES
                              COMPILE_OPTIONS -fno-sanitize=alignment)
  # stb_image (Debian's header, compiled here) calls memcpy(NULL, src, 0) for a PNG whose IDAT
  # chunk is empty (stbi__getn; fuzz/regressions/image/png_empty_idat.png): a valid file, and a
  # copy of nothing that glibc does not touch, but UBSan's nonnull-attribute check stops at it.
  # Only this check, only in this file.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/image/image_stb.cpp PROPERTIES
                              COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
endif()
target_include_directories(candela PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(candela SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(candela
  PUBLIC glm::glm fmt::fmt nlohmann_json::nlohmann_json TBB::tbb Threads::Threads
  PRIVATE embree OpenEXR::OpenEXR tinyobjloader::tinyobjloader OpenVDB::openvdb
          # TinyGLTF before assimp: assimp links Debian's libdraco, which exports its own,
          # incompatible copy of tinygltf::TinyGLTF; the first library that the dynamic linker
          # loads provides the symbols (docs/IMPORT.md, "Build").
          TinyGLTF::TinyGLTF assimp::assimp pugixml::pugixml ZLIB::ZLIB
          # gl/: headless OpenGL through EGL (../shared/notes/opengl.md, "CMake").
          OpenGL::OpenGL OpenGL::EGL)

# The viewer: a library of its own so that only the CLI links GLFW, Dear ImGui and GLX.
set(CANDELA_VIEWER_SOURCES)
include(${CMAKE_CURRENT_SOURCE_DIR}/gl/viewer/sources.cmake)
add_library(candela_viewer STATIC ${CANDELA_VIEWER_SOURCES})
target_link_libraries(candela_viewer PUBLIC candela PRIVATE glfw PkgConfig::IMGUI OpenGL::GL)
