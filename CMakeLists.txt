cmake_minimum_required(VERSION 3.16)
project(SLIM
  VERSION 0.1.0
  DESCRIPTION "Direct GPU ray casting of point-based implicit surfaces (SLIM) for VTK"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif ()

# AddressSanitizer + UndefinedBehaviorSanitizer build (Utilities/setup.sh: build-asan).
option(SLIM_SANITIZE "Build and test with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if (SLIM_SANITIZE)
  include("${CMAKE_SOURCE_DIR}/CMake/SLIMSanitizers.cmake")
endif ()

include(GNUInstallDirs)
include(CTest)

# Debian 12 ships VTK 9.1; the Python interpreter that can import it is /usr/bin/python3.
if (NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python that imports VTK")
endif ()

set(SLIM_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  FiltersCore FiltersGeneral FiltersSources FiltersGeometry
  IOCore IOXML IOPLY IOGeometry IOImage IOLegacy
  ImagingCore ImagingHybrid
  RenderingCore RenderingOpenGL2 RenderingLOD InteractionStyle
  RenderingAnnotation RenderingFreeType
  TestingCore TestingRendering
  WrappingPythonCore)
find_package(VTK 9.1 REQUIRED
  COMPONENTS ${SLIM_VTK_COMPONENTS})
message(STATUS "SLIM: VTK ${VTK_VERSION} from ${VTK_DIR}")

# Build-tree layout mirrors the install tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Test infrastructure shared by every module (see Testing/CMake/SLIMTesting.cmake).
set(SLIM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
  "Folder with the project's shared reference data (data/models, data/slim)")
include("${CMAKE_SOURCE_DIR}/Testing/CMake/SLIMTesting.cmake")

vtk_module_find_modules(slim_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Module")
# Module/ParaView is the ParaView plugin's module: it builds against ParaView's own VTK 9.2
# (Utilities/ParaView/build.sh), never in this VTK 9.1 build.
list(FILTER slim_module_files EXCLUDE REGEX "/Module/ParaView/")
vtk_module_scan(
  MODULE_FILES      ${slim_module_files}
  REQUEST_MODULES   SLIM::Core SLIM::Rendering SLIM::IO
  PROVIDES_MODULES  slim_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

vtk_module_python_default_destination(SLIM_PYTHON_DESTINATION)
vtk_module_build(
  MODULES                    ${slim_modules}
  INSTALL_EXPORT             SLIM
  CMAKE_DESTINATION          "${CMAKE_INSTALL_LIBDIR}/cmake/slim"
  # Headers in their own folder, not flat in PREFIX/include beside everything else.
  HEADERS_DESTINATION        "${CMAKE_INSTALL_INCLUDEDIR}/slim"
  VERSION                    "${PROJECT_VERSION}"
  SOVERSION                  "0"
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/ExternalData")

vtk_module_wrap_python(
  MODULES             ${slim_modules}
  PYTHON_PACKAGE      "vtkslim"
  MODULE_DESTINATION  "${SLIM_PYTHON_DESTINATION}"
  TARGET              SLIM::Python
  INSTALL_EXPORT      SLIM
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/slim"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)
# Installed extension modules find the SLIM libraries relative to themselves.
file(RELATIVE_PATH slim_python_to_lib
  "/prefix/${SLIM_PYTHON_DESTINATION}/vtkslim" "/prefix/${CMAKE_INSTALL_LIBDIR}")
foreach (module IN LISTS slim_modules)
  string(REPLACE "SLIM::" "vtkSLIM" python_target "${module}Python")
  if (TARGET "${python_target}")
    set_property(TARGET "${python_target}" PROPERTY INSTALL_RPATH "$ORIGIN/${slim_python_to_lib}")
  endif ()
endforeach ()
add_subdirectory(Module/Python)

# find_package(SLIM) from an install tree.
include(CMakePackageConfigHelpers)
string(REPLACE ";" " " SLIM_VTK_COMPONENTS_SPACED "${SLIM_VTK_COMPONENTS}")
configure_file(CMake/SLIMConfig.cmake.in "${CMAKE_BINARY_DIR}/SLIMConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/SLIMConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/SLIMConfig.cmake" "${CMAKE_BINARY_DIR}/SLIMConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/slim")

add_subdirectory(Utilities/SlimTool)
add_subdirectory(Utilities/Benchmarks)

# SLIM Studio (issue #13): SLIM::Qt (Module/Qt) and the slim-studio application, built
# where Qt5 and VTK's Qt support are installed (Module/Qt/CMakeLists.txt says what lacks).
option(SLIM_BUILD_STUDIO "Build SLIM::Qt and the slim-studio desktop application" ON)
if (SLIM_BUILD_STUDIO)
  # Here, not in Module/Qt: VTK's imported VTK::GUISupportQt (defined in this directory)
  # names Qt5::OpenGL, which must be visible where VTK's targets live.
  find_package(Qt5 5.15 QUIET COMPONENTS Widgets OpenGL Test)
  add_subdirectory(Module/Qt)
  if (TARGET SLIM::Qt)
    add_subdirectory(Utilities/SlimStudio)
  endif ()
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
  # The ParaView plugin's tests (built separately: Utilities/ParaView/build.sh, #15). Not in
  # the sanitizer build: the plugin and ParaView are not instrumented, so they would run the
  # same binaries a second time.
  if (NOT SLIM_SANITIZE)
    add_subdirectory(Module/ParaView/Testing)
  endif ()
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
  ExternalData_add_target(SLIMData)
endif ()
