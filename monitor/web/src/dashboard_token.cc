#include "quad/monitor/dashboard_token.h"

#include <fcntl.h>
#include <openssl/crypto.h>
#include <openssl/rand.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "quad/monitor/line_file.h"  // write_all

namespace quad {

std::string make_dashboard_token() {
  unsigned char bytes[32];
  if (RAND_bytes(bytes, sizeof bytes) != 1)
    throw std::runtime_error("dashboard token: OpenSSL's random generator failed");
  static const char hex[] = "0123456789abcdef";
  std::string t;
  for (unsigned char b : bytes) {
    t.push_back(hex[b >> 4]);
    t.push_back(hex[b & 15]);
  }
  return t;
}

void write_dashboard_token(const std::filesystem::path& path, const std::string& token) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0)
    throw std::runtime_error(path.string() +
                             ": cannot write the dashboard token: " + std::strerror(errno));
  // An existing file keeps its mode through O_CREAT: make it the owner's alone.
  const int err = ::fchmod(fd, 0600) != 0 ? errno : write_all(fd, token + "\n");
  ::close(fd);
  if (err != 0)
    throw std::runtime_error(path.string() +
                             ": cannot write the dashboard token: " + std::strerror(err));
}

std::string read_dashboard_token(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string t;
  if (!in || !std::getline(in, t) || t.empty())
    throw std::runtime_error(path.string() + ": no dashboard token in it");
  return t;
}

bool same_token(const std::string& given, const std::string& secret) {
  if (given.size() != secret.size() || secret.empty()) return false;  // the length is no secret
  return CRYPTO_memcmp(given.data(), secret.data(), secret.size()) == 0;
}

int write_refusal(const std::string& token, const std::string& authorization,
                  const std::string& origin, const std::string& host) {
  if (token.empty()) return 403;
  if (!origin.empty() && origin != "http://" + host) return 403;
  const std::string scheme = "Bearer ";
  if (authorization.compare(0, scheme.size(), scheme) != 0) return 401;
  return same_token(authorization.substr(scheme.size()), token) ? 0 : 401;
}

}  // namespace quad
