// Connects to the server given on the command line and asks for its health.
#include <iostream>

#include "foothold/client.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  foothold::ClientOptions options;
  options.max_attempts = 1;
  options.timeout = std::chrono::milliseconds(2000);
  auto client = foothold::Client::Connect(argv[1], options);
  if (!client.ok()) return 2;
  absl::Status health = (*client)->Health();
  std::cout << (health.ok() ? "SERVING" : std::string(health.message())) << "\n";
  return health.ok() ? 0 : 1;
}
