// `eurosim keys generate`: CURVE key pairs for the command link between a viewer and a robot.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>
#include <memory>

#include "app/Cli.h"
#include "net/CurveKeys.h"
#include "app/ExitCodes.h"

namespace eurosim::app {
namespace {

/// The key files of a set that already exist in `dir`.
std::vector<std::string> existing_key_files(const std::string& dir) {
  std::vector<std::string> out;
  for (const char* name : {"server.public", "server.secret", "client.public", "client.secret"}) {
    const std::string path = dir + "/" + name;
    std::error_code ec;
    if (std::filesystem::symlink_status(path, ec).type() != std::filesystem::file_type::not_found && !ec) out.push_back(path);
  }
  return out;
}

int run_keys_generate(const std::string& dir, bool force) {
  // A robot and its clients share these keys: replacing them silently would lock the team out.
  if (const std::vector<std::string> existing = existing_key_files(dir); !existing.empty() && !force) {
    std::cerr << "keys generate: " << existing.front() << " exists" << (existing.size() > 1 ? " (and " : "")
              << (existing.size() > 1 ? std::to_string(existing.size() - 1) + " more key files)" : "")
              << "; pass --force to replace the key set (robots and clients using the old keys will then refuse "
                 "each other)\n";
    return kExitBadInput;
  }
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
  auto force = std::make_shared<bool>(false);
  CLI::App* gen = keys->add_subcommand("generate", "Write a server and a client key pair (secret files mode 0600)");
  gen->add_option("--out", *dir, "Folder to write them to (created mode 0700 when missing)")->required();
  gen->add_flag("--force", *force, "Replace an existing key set in that folder (refused without it, exit 2)");
  gen->callback([&action, dir, force] { action = [dir, force] { return run_keys_generate(*dir, *force); }; });
}

}  // namespace eurosim::app
