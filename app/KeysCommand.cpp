// `eurosim keys generate`: CURVE key pairs for the command link between a viewer and a robot.
#include <iostream>
#include <memory>

#include "Cli.h"
#include "CurveKeys.h"
#include "ExitCodes.h"

namespace eurosim::app {
namespace {

int run_keys_generate(const std::string& dir) {
  const std::optional<net::KeyPair> server = net::generate_key_pair();
  const std::optional<net::KeyPair> client = net::generate_key_pair();
  if (!server || !client) {
    std::cerr << "keys generate: this libzmq has no CURVE support (it needs libsodium)\n";
    return kExitFailure;
  }
  if (const std::string error = net::write_key_files(dir, *server, *client); !error.empty()) {
    std::cerr << error << "\n";
    return kExitFailure;
  }
  std::cout << "wrote " << dir << "/server.public, server.secret, client.public, client.secret\n"
            << "robot:  eurosim robot --server-key " << dir << "/server.secret --allowed-client-key " << dir
            << "/client.public\n"
            << "client: --client-key " << dir << "/client.secret --server-public-key " << dir << "/server.public\n";
  return kExitOk;
}

}  // namespace

void add_keys_command(CLI::App& app, Action& action) {
  CLI::App* keys = app.add_subcommand("keys", "CURVE keys of the command link");
  keys->require_subcommand(1);
  auto dir = std::make_shared<std::string>();
  CLI::App* gen = keys->add_subcommand("generate", "Write a server and a client key pair (secret files mode 0600)");
  gen->add_option("--out", *dir, "Folder to write them to (created mode 0700 when missing)")->required();
  gen->callback([&action, dir] { action = [dir] { return run_keys_generate(*dir); }; });
}

}  // namespace eurosim::app
