# Added by paraview_plugin_build() in ../CMakeLists.txt (never add_subdirectory() it
# yourself: paraview_add_plugin() only works in that context).
#
# MODULES without MODULE_FILES: Faithful::Filters was built by the top-level
# vtk_module_build(); paraview_add_plugin() only wraps it for client-server, embeds the
# XML and links it (as TTK does for its modules).
paraview_add_plugin(FaithfulPlugin
  REQUIRED_ON_SERVER
  VERSION            "${PROJECT_VERSION}"
  MODULES            ${faithful_modules}
  SERVER_MANAGER_XML "${faithful_paraview_xml}"
  # Needs Qt5 Help (qhelpgenerator), not installed here.
  XML_DOCUMENTATION  OFF)

# Installed, the plugin finds libFaithfulFilters.so and libFaithfulCore.so in
# <prefix>/${CMAKE_INSTALL_LIBDIR}, i.e. $ORIGIN/../../.. from its own folder.
file(RELATIVE_PATH faithful_plugin_to_libdir
  "/prefix/${FAITHFUL_PARAVIEW_PLUGIN_INSTALL_DIR}"
  "/prefix/${CMAKE_INSTALL_LIBDIR}")
string(REGEX REPLACE "/$" "" faithful_plugin_to_libdir "${faithful_plugin_to_libdir}")
if (APPLE)
  set_property(TARGET FaithfulPlugin APPEND PROPERTY
    INSTALL_RPATH "@loader_path/${faithful_plugin_to_libdir}")
elseif (UNIX)
  set_property(TARGET FaithfulPlugin APPEND PROPERTY
    INSTALL_RPATH "$ORIGIN/${faithful_plugin_to_libdir}")
endif ()

# The linker here writes DT_RUNPATH, which serves only an object's own dependencies:
# libFaithfulFilters.so (installed without an RPATH) would not find libFaithfulCore.so
# through the plugin's. Linking the core into the plugin directly makes the loader map
# it from the plugin's RUNPATH first; --no-as-needed keeps that dependency even though
# the plugin calls no core symbol itself.
target_link_libraries(FaithfulPlugin PRIVATE Faithful::Core)
if (CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(FaithfulPlugin PRIVATE "LINKER:--no-as-needed")
endif ()
