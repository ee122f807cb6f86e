# What core/ needs, and nothing more: the whole project and a core-only configure share it.
find_package(Threads REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
# Physics: LP solver (COIN-OR Clp) and the URDF parser.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET GLOBAL clp)
find_package(urdfdom CONFIG REQUIRED)
