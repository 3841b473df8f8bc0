#include "quad/monitor/dashboard_token.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <openssl/crypto.h>
#include <openssl/rand.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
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

bool host_allowed(const std::string& host_header, const std::vector<std::string>& names) {
  if (host_header.empty()) return true;
  std::string host = host_header;
  for (char& c : host) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (host.front() == '[') {  // [v6] or [v6]:port
    const auto end = host.find(']');
    if (end == std::string::npos) return false;
    const std::string v6 = host.substr(1, end - 1);
    in6_addr a6{};
    return ::inet_pton(AF_INET6, v6.c_str(), &a6) == 1 &&
           (end + 1 == host.size() || host[end + 1] == ':');
  }
  if (const auto colon = host.find(':'); colon != std::string::npos) {
    const std::string port = host.substr(colon + 1);
    if (port.empty() || port.find_first_not_of("0123456789") != std::string::npos) return false;
    host.resize(colon);
  }
  in_addr a4{};
  if (::inet_pton(AF_INET, host.c_str(), &a4) == 1) return true;
  const std::string local = ".localhost";
  if (host == "localhost" || (host.size() > local.size() &&
                              host.compare(host.size() - local.size(), local.size(), local) == 0))
    return true;
  for (std::string n : names) {
    for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!n.empty() && n == host) return true;
  }
  return false;
}

}  // namespace quad
