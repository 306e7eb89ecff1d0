#include "net/CurveKeys.h"

#include <cerrno>
#include <cstring>

#include <sys/stat.h>
#include <zmq.h>

#include "core/common/AtomicFile.h"
#include "core/common/InputLimits.h"

namespace eurosim::net {
namespace {

bool make_private(const std::string& temp_path) { return ::chmod(temp_path.c_str(), 0600) == 0; }

bool is_z85_key(const std::string& s) {
  std::uint8_t raw[32];
  return s.size() == kZ85KeyChars && zmq_z85_decode(raw, s.c_str()) != nullptr;
}

std::string write_pair(const std::string& dir, const std::string& name, const KeyPair& pair) {
  const WriteResult pub = write_file_atomically(dir + "/" + name + ".public", pair.public_z85 + "\n");
  if (!pub.ok) return pub.error;
  // The folder is 0700, so the secret is never readable by others, not even as the temporary file; the hook
  // makes the final file 0600 before it gets its name.
  const WriteResult sec = write_file_atomically(dir + "/" + name + ".secret", pair.secret_z85 + "\n", make_private);
  return sec.ok ? std::string() : sec.error;
}

}  // namespace

std::optional<KeyPair> generate_key_pair() {
  char pub[kZ85KeyChars + 1];
  char sec[kZ85KeyChars + 1];
  if (zmq_curve_keypair(pub, sec) != 0) return std::nullopt;
  return KeyPair{pub, sec};
}

std::string write_key_files(const std::string& dir, const KeyPair& server, const KeyPair& client) {
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) return dir + ": cannot create: " + std::strerror(errno);
  if (std::string e = write_pair(dir, "server", server); !e.empty()) return e;
  return write_pair(dir, "client", client);
}

std::optional<std::string> read_key_file(const std::string& path, std::string& error) {
  std::string text;
  if (!read_whole_file(path, text, error, kMaxKeyFileBytes)) {
    error = path + ": " + error;
    return std::nullopt;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  if (!is_z85_key(text)) {
    error = path + ": expected a CURVE key: 40 Z85 characters (eurosim keys generate writes them)";
    return std::nullopt;
  }
  return text;
}

std::string public_of(const std::string& secret_z85) {
  char pub[kZ85KeyChars + 1];
  if (!is_z85_key(secret_z85) || zmq_curve_public(pub, secret_z85.c_str()) != 0) return {};
  return pub;
}

std::optional<ServerCurve> load_server_curve(const std::string& secret_path, const std::vector<std::string>& allowed_paths,
                                             std::string& error) {
  ServerCurve curve;
  std::optional<std::string> secret = read_key_file(secret_path, error);
  if (!secret) return std::nullopt;
  curve.secret_z85 = *secret;
  for (const std::string& path : allowed_paths) {
    std::optional<std::string> key = read_key_file(path, error);
    if (!key) return std::nullopt;
    curve.allowed_client_public_z85.push_back(*key);
  }
  if (curve.allowed_client_public_z85.empty()) {
    error = "no allowed client key: give at least one client public key file";
    return std::nullopt;
  }
  return curve;
}

std::optional<ClientCurve> load_client_curve(const std::string& secret_path, const std::string& server_public_path,
                                             std::string& error) {
  std::optional<std::string> secret = read_key_file(secret_path, error);
  if (!secret) return std::nullopt;
  std::optional<std::string> server = read_key_file(server_public_path, error);
  if (!server) return std::nullopt;
  return ClientCurve{*secret, *server};
}

}  // namespace eurosim::net
