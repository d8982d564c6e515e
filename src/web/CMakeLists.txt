# The web server of `helixscan serve` (SPEC §6, docs/api.md): the JSON API over the acquisition
# and processing layers, and the built front end of web/.
# cpp-httplib from Debian (libcpp-httplib-dev) is a compiled library found through pkg-config;
# its Cflags carry the feature defines (OpenSSL, zlib, brotli) that fix the class layouts.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

helix_library(web
  SOURCES
    http_error.cpp
    http_util.cpp
    data_dir.cpp
    security.cpp
    static_files.cpp
    geometry_bin.cpp
    device_session.cpp
    scan_store.cpp
    param_tables.cpp
    routes_core.cpp
    routes_device.cpp
    routes_scans.cpp
    routes_plan.cpp
    routes_acquisition.cpp
    acquisition_session.cpp
    scan_processing.cpp
    routes_process.cpp
    routes_scan_manage.cpp
    server.cpp
  PUBLIC_DEPS helix_app helix_process helix_acquire helix_drivers helix_io helix_core PkgConfig::HTTPLIB
              nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
)
# The page is served from the front end's build output (web/package.json "build").
target_compile_definitions(helix_web PRIVATE HELIX_WEB_DIR="${PROJECT_SOURCE_DIR}/web/dist")
# g++ 12 at -O3 reports ParamTable::describe()'s visit over member pointers of other types as
# out-of-bounds reads of the defaults object (a false positive; clang and -O0 are silent).
set_source_files_properties(param_tables.cpp PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds")
# Most of a file's compile time here is nlohmann/json and cpp-httplib: parsing them and compiling
# the same template instances again in each file. Three unity batches share that work. Eigen comes
# first in a batch: httplib.h includes <resolv.h>, whose macro _res is a parameter name in Eigen's
# product kernels, so Eigen parsed after httplib.h in the same batch does not compile.
set_target_properties(helix_web PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6
                      UNITY_BUILD_CODE_BEFORE_INCLUDE "#include <Eigen/Core>")
