#pragma once
/// CURVE key pairs for the command link, as Z85 text files (40 characters and a newline):
///   DIR/server.public  DIR/server.secret  DIR/client.public  DIR/client.secret
/// Secret files are mode 0600 and the folder is created 0700. Every file is written atomically.
#include <optional>
#include <string>
#include <vector>

namespace eurosim::net {

inline constexpr std::size_t kZ85KeyChars = 40;

struct KeyPair {
  std::string public_z85;
  std::string secret_z85;
};

/// A fresh key pair (zmq_curve_keypair); nullopt when libzmq was built without CURVE.
std::optional<KeyPair> generate_key_pair();
/// Writes the server and the client key pair to `dir` (created when missing); empty or the error.
std::string write_key_files(const std::string& dir, const KeyPair& server, const KeyPair& client);
/// Reads one Z85 key file (a public or secret key); nullopt with `error` naming the file when it is not one.
std::optional<std::string> read_key_file(const std::string& path, std::string& error);
/// The public key of a Z85 secret key (zmq_curve_public); empty when `secret_z85` is not a key.
std::string public_of(const std::string& secret_z85);

/// The CURVE settings of the command server: its secret key and the client public keys it accepts.
struct ServerCurve {
  std::string secret_z85;
  std::vector<std::string> allowed_client_public_z85;
};

/// The CURVE settings of a command client.
struct ClientCurve {
  std::string secret_z85;
  std::string server_public_z85;
};

/// Reads the server's secret key file and the allowed client public key files; nullopt with `error`.
std::optional<ServerCurve> load_server_curve(const std::string& secret_path, const std::vector<std::string>& allowed_paths,
                                             std::string& error);
/// Reads the client's secret key file and the server's public key file; nullopt with `error`.
std::optional<ClientCurve> load_client_curve(const std::string& secret_path, const std::string& server_public_path,
                                             std::string& error);

}  // namespace eurosim::net
