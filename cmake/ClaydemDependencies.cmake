# Third-party dependencies, all from Debian 12's packages (scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
# The double-precision Bullet build; its .pc defines BT_USE_DOUBLE_PRECISION.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(CLAYDEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(CLAYDEM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
