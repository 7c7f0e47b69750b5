# The Python package `faithful`: VTK's wrappers of Faithful::Filters plus __init__.py.
vtk_module_wrap_python(
  MODULES ${faithful_modules}
  TARGET Faithful::Python
  PYTHON_PACKAGE "faithful"
  MODULE_DESTINATION "${FAITHFUL_PYTHON_PACKAGE_DIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION "${FAITHFUL_CMAKE_DIR}"
  INSTALL_EXPORT FaithfulPython
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)

set(faithful_init "${CMAKE_BINARY_DIR}/${FAITHFUL_PYTHON_PACKAGE_DIR}/faithful/__init__.py")
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/__init__.py" "${faithful_init}" COPYONLY)
install(FILES "${faithful_init}" DESTINATION "${FAITHFUL_PYTHON_PACKAGE_DIR}/faithful")
