// Where footholdd finds its default robots and surfaces when --deploy-dir is not given:
// share/foothold beside the directory of the running executable (bin/../share/foothold), the
// layout of both the build tree and an installed prefix. Nothing of the source tree is
// compiled into the binary, so a copied or installed daemon still finds its defaults.
#ifndef FOOTHOLD_SERVER_DEFAULT_DEPLOY_DIR_H_
#define FOOTHOLD_SERVER_DEFAULT_DEPLOY_DIR_H_

#include <string>

namespace foothold::server {

// bin/../share/foothold of /proc/self/exe; "share/foothold" (relative to the working
// directory) if the executable's path cannot be read.
std::string DefaultDeployDir();

}  // namespace foothold::server

#endif  // FOOTHOLD_SERVER_DEFAULT_DEPLOY_DIR_H_
